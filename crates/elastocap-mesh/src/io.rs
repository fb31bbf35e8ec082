//! Files: VTU (VTK XML unstructured grid, ASCII) out and in, gmsh MSH 4.1 (ASCII) in.
//!
//! Size: VTU writer and reader and the gmsh MSH reader with their round-trip and corruption tests.
//!
//! Readers keep the tetrahedra, ignore lower-dimensional cells (boundary triangles, lines,
//! points), drop vertices no tetrahedron uses, and check the result with
//! [`TetMesh::validate`], so an inverted cell or a non-manifold surface is rejected with what
//! is wrong. Parse errors name the 1-based line where parsing failed.

use crate::{Error, TetMesh};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// VTK cell type of a 4-node tetrahedron.
const VTK_TETRA: u64 = 10;
/// gmsh element type of a 4-node tetrahedron.
const MSH_TET4: u64 = 4;

fn io_err(path: &Path, source: std::io::Error) -> Error {
    Error::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Whitespace-separated tokens with their 1-based line numbers.
struct Tokens<'a> {
    toks: Vec<(usize, &'a str)>,
    pos: usize,
    path: PathBuf,
    /// Line reported at the end of input.
    last_line: usize,
}

impl<'a> Tokens<'a> {
    fn new(text: &'a str, first_line: usize, path: &Path) -> Self {
        let mut toks = Vec::new();
        let mut last_line = first_line;
        for (k, line) in text.split('\n').enumerate() {
            last_line = first_line + k;
            for t in line.split_whitespace() {
                toks.push((first_line + k, t));
            }
        }
        Tokens {
            toks,
            pos: 0,
            path: path.to_path_buf(),
            last_line,
        }
    }
    fn err(&self, line: usize, what: String) -> Error {
        Error::Parse {
            path: self.path.clone(),
            line,
            what,
        }
    }
    fn next(&mut self, what: &str) -> Result<(usize, &'a str), Error> {
        match self.toks.get(self.pos) {
            Some(&t) => {
                self.pos += 1;
                Ok(t)
            }
            None => Err(self.err(
                self.last_line,
                format!("unexpected end of input, expected {what}"),
            )),
        }
    }
    fn peek(&self) -> Option<(usize, &'a str)> {
        self.toks.get(self.pos).copied()
    }
    fn f64(&mut self, what: &str) -> Result<f64, Error> {
        let (line, t) = self.next(what)?;
        match t.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.err(
                line,
                format!("expected {what} (a finite number), found '{t}'"),
            )),
        }
    }
    fn u64(&mut self, what: &str) -> Result<u64, Error> {
        let (line, t) = self.next(what)?;
        t.parse::<u64>().map_err(|_| {
            self.err(
                line,
                format!("expected {what} (a non-negative integer), found '{t}'"),
            )
        })
    }
    fn expect(&mut self, word: &str) -> Result<(), Error> {
        let (line, t) = self.next(word)?;
        if t == word {
            Ok(())
        } else {
            Err(self.err(line, format!("expected '{word}', found '{t}'")))
        }
    }
}

/// Keeps only the vertices the cells use, in their original order.
fn compact(vertices: Vec<[f64; 3]>, tets: Vec<[usize; 4]>) -> (Vec<[f64; 3]>, Vec<[usize; 4]>) {
    let mut used = vec![false; vertices.len()];
    for t in &tets {
        for &i in t {
            used[i] = true;
        }
    }
    let mut map = vec![usize::MAX; vertices.len()];
    let mut out = Vec::new();
    for (i, p) in vertices.into_iter().enumerate() {
        if used[i] {
            map[i] = out.len();
            out.push(p);
        }
    }
    let tets = tets.into_iter().map(|t| t.map(|i| map[i])).collect();
    (out, tets)
}

/// Checks extra data arrays of [`TetMesh::write_vtu_with`]: `len` values each, and names that
/// are safe in an XML attribute, distinct, and not one of `builtin`.
fn check_data(
    what: &'static str,
    arrays: &[(&str, &[f64])],
    len: usize,
    allowed_len: &'static str,
    builtin: &[&str],
) -> Result<(), Error> {
    for (k, (name, values)) in arrays.iter().enumerate() {
        if values.len() != len {
            return Err(Error::InvalidParameter {
                name: what,
                value: values.len() as f64,
                allowed: allowed_len,
            });
        }
        let safe = !name.is_empty()
            && name
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b"_-.".contains(&b));
        let repeated = arrays[..k].iter().any(|(n, _)| n == name);
        if !safe || repeated || builtin.contains(name) {
            return Err(Error::InvalidParameter {
                name: what,
                value: k as f64,
                allowed: "array names of ASCII letters, digits, '_', '-' and '.', each used once \
                          and none of the built-in boundary, surface, radius_ratio",
            });
        }
    }
    Ok(())
}

/// Appends one `Float64` DataArray per `(name, values)`.
fn push_arrays(s: &mut String, arrays: &[(&str, &[f64])]) {
    for (name, values) in arrays {
        let _ = writeln!(
            s,
            "        <DataArray type=\"Float64\" Name=\"{name}\" format=\"ascii\">"
        );
        for v in *values {
            let _ = writeln!(s, "{v}");
        }
        s.push_str("        </DataArray>\n");
    }
}

impl TetMesh {
    /// Writes the mesh as a VTK XML unstructured grid (ASCII `.vtu`, readable by ParaView and
    /// meshio), with cell data `surface` (1 when the cell has a boundary face) and
    /// `radius_ratio` (3r_in/R_circ), and point data `boundary` (1 on the surface).
    ///
    /// Coordinates are written in Rust's shortest round-trip form, so reading gives the same
    /// numbers back. [`TetMesh::write_vtu_with`] writes extra arrays beside these.
    ///
    /// ```
    /// let m = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
    /// let path = std::env::temp_dir().join("elastocap-doctest-ball.vtu");
    /// m.write_vtu(&path).unwrap();
    /// assert_eq!(elastocap_mesh::TetMesh::read_vtu(&path).unwrap(), m);
    /// ```
    pub fn write_vtu(&self, path: impl AsRef<Path>) -> Result<(), Error> {
        self.write_vtu_with(path, &[], &[])
    }

    /// [`TetMesh::write_vtu`] with extra scalar arrays: `point_data` holds `(name, values)` with
    /// one value per vertex, `cell_data` one value per tetrahedron, written as `Float64` after
    /// the built-in `boundary` (point data) and `surface`, `radius_ratio` (cell data), in the
    /// order given. Values use Rust's shortest round-trip form (`NaN`, `inf` for non-finite
    /// ones). [`TetMesh::read_vtu`] ignores every point and cell data array, so the mesh reads
    /// back the same.
    ///
    /// Like [`TetMesh::write_vtu`] this computes the topology and so needs a valid mesh
    /// ([`TetMesh::validate`]: no inverted cell).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] named `point_data` or `cell_data` when an array has the wrong
    /// length (`value` is the length given) or a name that is empty, not made of ASCII letters,
    /// digits, `_`, `-` and `.`, repeated, or one of the built-in names (`value` is the array's
    /// index); the topology's [`Error::InvalidMesh`]; [`Error::Io`].
    ///
    /// ```
    /// let m = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
    /// let height: Vec<f64> = m.vertices.iter().map(|p| p[2]).collect();
    /// let volume: Vec<f64> = (0..m.tets.len()).map(|t| m.tet_volume(t)).collect();
    /// let path = std::env::temp_dir().join("elastocap-doctest-ball-with.vtu");
    /// m.write_vtu_with(&path, &[("height", &height)], &[("volume", &volume)]).unwrap();
    /// assert_eq!(elastocap_mesh::TetMesh::read_vtu(&path).unwrap(), m);
    /// // One value per vertex, or the array is rejected.
    /// assert!(m.write_vtu_with(&path, &[("height", &volume)], &[]).is_err());
    /// ```
    pub fn write_vtu_with(
        &self,
        path: impl AsRef<Path>,
        point_data: &[(&str, &[f64])],
        cell_data: &[(&str, &[f64])],
    ) -> Result<(), Error> {
        let path = path.as_ref();
        self.check_arrays(point_data, cell_data)?;
        let topo = self.topology()?;
        self.write_vtu_at(path, &topo, None, point_data, cell_data)
    }

    /// [`TetMesh::write_vtu_with`] for the mesh deformed to `positions` (one per vertex): the
    /// boundary and surface flags come from this (undeformed, valid) mesh's topology, so a
    /// deformed state with inverted or degenerate cells is written too — the state a user most
    /// needs to look at. `radius_ratio` is that of the deformed cells (unsigned: mark inverted
    /// cells with a cell array of your own, e.g. the signed volume ratio).
    ///
    /// # Errors
    /// As [`TetMesh::write_vtu_with`], and [`Error::InvalidParameter`] named `positions` when
    /// it does not hold one finite point per vertex (`value` is its length).
    ///
    /// ```
    /// let m = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
    /// // Flip one vertex through the centre: cells invert, the file is still written.
    /// let mut x = m.vertices.clone();
    /// x[0] = [-x[0][0], -x[0][1], -x[0][2]];
    /// let path = std::env::temp_dir().join("elastocap-doctest-ball-deformed.vtu");
    /// m.write_vtu_deformed(&path, &x, &[], &[]).unwrap();
    /// // ParaView and meshio read it; this crate's reader refuses the inverted cells.
    /// assert!(elastocap_mesh::TetMesh::read_vtu(&path).is_err());
    /// ```
    pub fn write_vtu_deformed(
        &self,
        path: impl AsRef<Path>,
        positions: &[[f64; 3]],
        point_data: &[(&str, &[f64])],
        cell_data: &[(&str, &[f64])],
    ) -> Result<(), Error> {
        let path = path.as_ref();
        if positions.len() != self.vertices.len()
            || positions.iter().flatten().any(|v| !v.is_finite())
        {
            return Err(Error::InvalidParameter {
                name: "positions",
                value: positions.len() as f64,
                allowed: "one finite point per vertex of the mesh",
            });
        }
        self.check_arrays(point_data, cell_data)?;
        let topo = self.topology()?;
        self.write_vtu_at(path, &topo, Some(positions), point_data, cell_data)
    }

    /// The extra arrays of the VTU writers: one value per vertex / per cell, names allowed.
    fn check_arrays(
        &self,
        point_data: &[(&str, &[f64])],
        cell_data: &[(&str, &[f64])],
    ) -> Result<(), Error> {
        check_data(
            "point_data",
            point_data,
            self.vertices.len(),
            "one value per vertex",
            &["boundary"],
        )?;
        check_data(
            "cell_data",
            cell_data,
            self.tets.len(),
            "one value per tetrahedron",
            &["surface", "radius_ratio"],
        )
    }

    /// The VTU writer: `topo` of this mesh, points `positions` (this mesh's own when `None`);
    /// arrays already checked.
    fn write_vtu_at(
        &self,
        path: &Path,
        topo: &crate::Topology,
        positions: Option<&[[f64; 3]]>,
        point_data: &[(&str, &[f64])],
        cell_data: &[(&str, &[f64])],
    ) -> Result<(), Error> {
        let deformed = positions.map(|p| TetMesh {
            vertices: p.to_vec(),
            tets: self.tets.clone(),
        });
        let at = deformed.as_ref().unwrap_or(self);
        let quality = at.quality();
        let mut cell_surface = vec![0u8; self.tets.len()];
        for &t in &topo.surface_triangle_tet {
            cell_surface[t] = 1;
        }
        let extra: usize = point_data
            .iter()
            .chain(cell_data)
            .map(|(_, v)| v.len())
            .sum();
        let mut s =
            String::with_capacity(64 * (self.vertices.len() + self.tets.len()) + 24 * extra + 1024);
        s.push_str("<?xml version=\"1.0\"?>\n");
        s.push_str("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
        s.push_str("  <UnstructuredGrid>\n");
        let _ = writeln!(
            s,
            "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
            self.vertices.len(),
            self.tets.len()
        );
        s.push_str("      <PointData>\n        <DataArray type=\"UInt8\" Name=\"boundary\" format=\"ascii\">\n");
        for &b in &topo.vertex_on_surface {
            let _ = writeln!(s, "{}", b as u8);
        }
        s.push_str("        </DataArray>\n");
        push_arrays(&mut s, point_data);
        s.push_str("      </PointData>\n");
        s.push_str("      <CellData>\n        <DataArray type=\"UInt8\" Name=\"surface\" format=\"ascii\">\n");
        for &c in &cell_surface {
            let _ = writeln!(s, "{c}");
        }
        s.push_str("        </DataArray>\n        <DataArray type=\"Float64\" Name=\"radius_ratio\" format=\"ascii\">\n");
        for r in &quality.radius_ratios {
            let _ = writeln!(s, "{r}");
        }
        s.push_str("        </DataArray>\n");
        push_arrays(&mut s, cell_data);
        s.push_str("      </CellData>\n");
        s.push_str("      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
        for p in &at.vertices {
            let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
        }
        s.push_str("        </DataArray>\n      </Points>\n      <Cells>\n");
        s.push_str("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
        for t in &self.tets {
            let _ = writeln!(s, "{} {} {} {}", t[0], t[1], t[2], t[3]);
        }
        s.push_str("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
        for k in 0..self.tets.len() {
            let _ = writeln!(s, "{}", 4 * (k + 1));
        }
        s.push_str("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
        for _ in 0..self.tets.len() {
            let _ = writeln!(s, "{VTK_TETRA}");
        }
        s.push_str("        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
        std::fs::write(path, s).map_err(|e| io_err(path, e))
    }

    /// Reads an ASCII VTU file (one piece; tetrahedra kept, other cells ignored).
    pub fn read_vtu(path: impl AsRef<Path>) -> Result<TetMesh, Error> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| io_err(path, e))?;
        parse_vtu(&text, path)
    }

    /// Reads a gmsh MSH 4.1 ASCII file (tetrahedra kept, other elements ignored).
    pub fn read_msh(path: impl AsRef<Path>) -> Result<TetMesh, Error> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| io_err(path, e))?;
        parse_msh(&text, path)
    }
}

fn line_of(text: &str, byte: usize) -> usize {
    text.as_bytes()[..byte.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// The value of attribute `name` in the tag text `tag` (between `<` and `>`).
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let mut rest = tag;
    while let Some(i) = rest.find(name) {
        let before_ok = i == 0 || rest.as_bytes()[i - 1].is_ascii_whitespace();
        let after = &rest[i + name.len()..];
        let after_trim = after.trim_start();
        if before_ok && after_trim.starts_with('=') {
            let v = after_trim[1..].trim_start();
            let q = v.chars().next()?;
            if q == '"' || q == '\'' {
                let end = v[1..].find(q)?;
                return Some(&v[1..1 + end]);
            }
            return None;
        }
        rest = &rest[i + name.len()..];
    }
    None
}

/// A `<DataArray>`: its attributes and body with the line it starts on.
struct Array<'a> {
    tag: &'a str,
    body: &'a str,
    body_line: usize,
    tag_line: usize,
}

fn parse_vtu(text: &str, path: &Path) -> Result<TetMesh, Error> {
    let perr = |line: usize, what: String| Error::Parse {
        path: path.to_path_buf(),
        line,
        what,
    };
    let Some(root) = text.find("<VTKFile") else {
        return Err(perr(1, "no <VTKFile> element: not a VTK XML file".into()));
    };
    let root_end = text[root..]
        .find('>')
        .map(|e| root + e)
        .ok_or_else(|| perr(line_of(text, root), "unterminated <VTKFile> tag".into()))?;
    let root_tag = &text[root..root_end];
    if attr(root_tag, "type") != Some("UnstructuredGrid") {
        return Err(perr(
            line_of(text, root),
            "VTKFile type is not UnstructuredGrid".into(),
        ));
    }
    if text.contains("<AppendedData") {
        let at = text.find("<AppendedData").unwrap_or(0);
        return Err(perr(
            line_of(text, at),
            "appended (binary) data is not supported; write ASCII".into(),
        ));
    }
    let piece = text
        .find("<Piece")
        .ok_or_else(|| perr(line_of(text, root), "no <Piece> element".into()))?;
    if text[piece + 6..].contains("<Piece") {
        let at = piece + 6 + text[piece + 6..].find("<Piece").unwrap_or(0);
        return Err(perr(
            line_of(text, at),
            "more than one <Piece> is not supported".into(),
        ));
    }
    let piece_end = text[piece..]
        .find('>')
        .map(|e| piece + e)
        .ok_or_else(|| perr(line_of(text, piece), "unterminated <Piece> tag".into()))?;
    let ptag = &text[piece..piece_end];
    let count = |name: &str| -> Result<usize, Error> {
        attr(ptag, name)
            .and_then(|v| v.trim().parse().ok())
            .ok_or_else(|| {
                perr(
                    line_of(text, piece),
                    format!("<Piece> lacks a valid {name}"),
                )
            })
    };
    let (np, nc) = (count("NumberOfPoints")?, count("NumberOfCells")?);

    // Collect the DataArrays inside <Points> and <Cells>.
    let section = |name: &str| -> Result<(usize, usize), Error> {
        let open = format!("<{name}");
        let close = format!("</{name}>");
        let s = text
            .find(&open)
            .ok_or_else(|| perr(line_of(text, piece), format!("no <{name}> section")))?;
        let e = text[s..]
            .find(&close)
            .map(|e| s + e)
            .ok_or_else(|| perr(line_of(text, s), format!("<{name}> is not closed")))?;
        Ok((s, e))
    };
    let arrays = |(s, e): (usize, usize)| -> Result<Vec<Array<'_>>, Error> {
        let mut out = Vec::new();
        let mut at = s;
        while let Some(i) = text[at..e].find("<DataArray") {
            let start = at + i;
            let tag_end = text[start..e]
                .find('>')
                .map(|x| start + x)
                .ok_or_else(|| perr(line_of(text, start), "unterminated <DataArray> tag".into()))?;
            let tag = &text[start..tag_end];
            if tag.ends_with('/') {
                at = tag_end + 1;
                continue;
            }
            let body_start = tag_end + 1;
            let body_end = text[body_start..e]
                .find("</DataArray>")
                .map(|x| body_start + x)
                .ok_or_else(|| perr(line_of(text, start), "<DataArray> is not closed".into()))?;
            let fmt = attr(tag, "format").unwrap_or("ascii");
            if fmt != "ascii" {
                return Err(perr(
                    line_of(text, start),
                    format!("DataArray format '{fmt}' is not supported; write ASCII"),
                ));
            }
            out.push(Array {
                tag,
                body: &text[body_start..body_end],
                body_line: line_of(text, body_start),
                tag_line: line_of(text, start),
            });
            at = body_end + 12;
        }
        Ok(out)
    };
    let pts_arrays = arrays(section("Points")?)?;
    let cell_arrays = arrays(section("Cells")?)?;
    let points = pts_arrays
        .first()
        .ok_or_else(|| perr(line_of(text, piece), "<Points> has no DataArray".into()))?;
    if attr(points.tag, "NumberOfComponents").map(str::trim) != Some("3") {
        return Err(perr(
            points.tag_line,
            "point DataArray must have NumberOfComponents=\"3\"".into(),
        ));
    }
    let mut tk = Tokens::new(points.body, points.body_line, path);
    // Reserve no more than the array's text can hold (three numbers need at least six bytes):
    // a hostile NumberOfPoints must not allocate before the data is there.
    let mut vertices = Vec::with_capacity(np.min(points.body.len() / 6 + 1));
    for _ in 0..np {
        vertices.push([
            tk.f64("x coordinate")?,
            tk.f64("y coordinate")?,
            tk.f64("z coordinate")?,
        ]);
    }
    if let Some((line, t)) = tk.peek() {
        return Err(perr(
            line,
            format!("more point data than NumberOfPoints = {np} (found '{t}')"),
        ));
    }
    let named = |n: &str| {
        cell_arrays
            .iter()
            .find(|a| attr(a.tag, "Name") == Some(n))
            .ok_or_else(|| {
                perr(
                    line_of(text, piece),
                    format!("<Cells> lacks the '{n}' DataArray"),
                )
            })
    };
    let (conn, offs, types) = (named("connectivity")?, named("offsets")?, named("types")?);
    let read_ints = |a: &Array, n: Option<usize>, what: &str| -> Result<Vec<(usize, u64)>, Error> {
        let mut tk = Tokens::new(a.body, a.body_line, path);
        let mut v = Vec::new();
        while let Some((line, _)) = tk.peek() {
            v.push((line, tk.u64(what)?));
        }
        if let Some(n) = n
            && v.len() != n
        {
            return Err(perr(
                a.tag_line,
                format!("'{what}' has {} entries, NumberOfCells = {n}", v.len()),
            ));
        }
        Ok(v)
    };
    let offsets = read_ints(offs, Some(nc), "offsets")?;
    let types = read_ints(types, Some(nc), "types")?;
    let connectivity = read_ints(conn, None, "connectivity")?;
    let mut tets = Vec::new();
    let mut prev = 0usize;
    for k in 0..nc {
        let (line, end) = (offsets[k].0, offsets[k].1 as usize);
        if end < prev || end > connectivity.len() {
            return Err(perr(
                line,
                format!("offset {end} of cell {k} is out of order or beyond the connectivity"),
            ));
        }
        let nodes = &connectivity[prev..end];
        if types[k].1 == VTK_TETRA {
            if nodes.len() != 4 {
                return Err(perr(
                    line,
                    format!("tetrahedron {k} has {} nodes", nodes.len()),
                ));
            }
            let mut t = [0usize; 4];
            for (j, &(l, v)) in nodes.iter().enumerate() {
                if v as usize >= np {
                    return Err(perr(l, format!("cell {k} refers to point {v} of {np}")));
                }
                t[j] = v as usize;
            }
            tets.push(t);
        }
        prev = end;
    }
    let (vertices, tets) = compact(vertices, tets);
    TetMesh::new(vertices, tets)
}

fn parse_msh(text: &str, path: &Path) -> Result<TetMesh, Error> {
    let mut tk = Tokens::new(text, 1, path);
    let mut nodes: Vec<(u64, [f64; 3])> = Vec::new();
    let mut elements: Vec<(usize, [u64; 4])> = Vec::new();
    let mut seen_format = false;
    while let Some((line, t)) = tk.peek() {
        tk.pos += 1;
        match t {
            "$MeshFormat" => {
                let (l, v) = tk.next("version")?;
                if v != "4.1" {
                    return Err(tk.err(
                        l,
                        format!("MSH version {v} is not supported; export MSH 4.1"),
                    ));
                }
                let ft = tk.u64("file type")?;
                if ft != 0 {
                    return Err(tk.err(l, "binary MSH is not supported; export ASCII".into()));
                }
                let _ = tk.u64("data size")?;
                tk.expect("$EndMeshFormat")?;
                seen_format = true;
            }
            "$Nodes" => {
                let blocks = tk.u64("number of entity blocks")?;
                let total = tk.u64("number of nodes")?;
                let _ = (tk.u64("min node tag")?, tk.u64("max node tag")?);
                // Never more than the text can hold (a node takes at least eight bytes): a
                // hostile count must not allocate before the data is there.
                nodes.reserve(total.min(text.len() as u64 / 8 + 1) as usize);
                for _ in 0..blocks {
                    let dim = tk.u64("entity dimension")?;
                    let _tag = tk.u64("entity tag")?;
                    let parametric = tk.u64("parametric flag")?;
                    let n = tk.u64("nodes in block")? as usize;
                    let mut tags = Vec::with_capacity(n.min(text.len() / 2 + 1));
                    for _ in 0..n {
                        tags.push(tk.u64("node tag")?);
                    }
                    for tag in tags {
                        let p = [tk.f64("x")?, tk.f64("y")?, tk.f64("z")?];
                        if parametric == 1 {
                            // One parametric coordinate per dimension of the entity; unused.
                            for _ in 0..dim {
                                let _ = tk.f64("parametric coordinate")?;
                            }
                        }
                        nodes.push((tag, p));
                    }
                }
                if nodes.len() as u64 != total {
                    return Err(tk.err(
                        line,
                        format!(
                            "$Nodes announces {total} nodes, blocks hold {}",
                            nodes.len()
                        ),
                    ));
                }
                tk.expect("$EndNodes")?;
            }
            "$Elements" => {
                let blocks = tk.u64("number of entity blocks")?;
                let _total = tk.u64("number of elements")?;
                let _ = (tk.u64("min element tag")?, tk.u64("max element tag")?);
                for _ in 0..blocks {
                    let _dim = tk.u64("entity dimension")?;
                    let _tag = tk.u64("entity tag")?;
                    let (lt, ty) = (
                        tk.peek().map(|x| x.0).unwrap_or(line),
                        tk.u64("element type")?,
                    );
                    let n = tk.u64("elements in block")?;
                    let per = match ty {
                        15 => 1,
                        1 => 2,
                        2 => 3,
                        3 => 4,
                        MSH_TET4 => 4,
                        8 => 3,
                        9 => 6,
                        11 => 10,
                        _ => return Err(tk.err(lt, format!("element type {ty} is not supported (4-node tetrahedra, with optional points, lines, triangles)"))),
                    };
                    if ty == 11 {
                        return Err(tk.err(lt, "second-order tetrahedra (type 11) are not supported; export first order".into()));
                    }
                    for _ in 0..n {
                        let (l, _) = tk.peek().unwrap_or((line, ""));
                        let _etag = tk.u64("element tag")?;
                        let mut v = [0u64; 4];
                        for k in 0..per {
                            let x = tk.u64("node tag")?;
                            if k < 4 {
                                v[k] = x;
                            }
                        }
                        if ty == MSH_TET4 {
                            elements.push((l, v));
                        }
                    }
                }
                tk.expect("$EndElements")?;
            }
            s if s.starts_with('$') && !s.starts_with("$End") => {
                // Unknown or unneeded section ($PhysicalNames, $Entities, ...): skip it.
                let end = format!("$End{}", &s[1..]);
                loop {
                    let (_, x) = tk.next(&end)?;
                    if x == end {
                        break;
                    }
                }
            }
            other => {
                return Err(tk.err(
                    line,
                    format!("expected a section such as $Nodes, found '{other}'"),
                ));
            }
        }
    }
    if !seen_format {
        return Err(tk.err(1, "no $MeshFormat section: not a gmsh MSH file".into()));
    }
    let mut index = std::collections::HashMap::with_capacity(nodes.len());
    for (i, (tag, _)) in nodes.iter().enumerate() {
        index.insert(*tag, i);
    }
    let mut tets = Vec::with_capacity(elements.len());
    for (line, v) in elements {
        let mut t = [0usize; 4];
        for k in 0..4 {
            t[k] = *index.get(&v[k]).ok_or_else(|| {
                tk.err(line, format!("element refers to undefined node {}", v[k]))
            })?;
        }
        tets.push(t);
    }
    let vertices = nodes.into_iter().map(|(_, p)| p).collect();
    let (vertices, tets) = compact(vertices, tets);
    TetMesh::new(vertices, tets)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("elastocap-mesh-io-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    #[test]
    fn attributes() {
        assert_eq!(
            attr(
                "<Piece NumberOfPoints=\"12\" NumberOfCells='3'",
                "NumberOfCells"
            ),
            Some("3")
        );
        assert_eq!(
            attr("<DataArray type=\"Int64\" Name=\"offsets\"", "Name"),
            Some("offsets")
        );
        assert_eq!(attr("<DataArray xName=\"a\"", "Name"), None);
    }

    #[test]
    fn vtu_round_trip_is_exact() {
        let m = crate::ball(1.0, 0.4, 3).unwrap();
        let p = tmp("rt.vtu");
        m.write_vtu(&p).unwrap();
        let r = TetMesh::read_vtu(&p).unwrap();
        assert_eq!(m, r);
    }

    #[test]
    fn vtu_with_extra_arrays_reads_back_and_holds_them() {
        let m = crate::ball(1.0, 0.5, 2).unwrap();
        let p = tmp("with.vtu");
        let x: Vec<f64> = m.vertices.iter().map(|v| v[0]).collect();
        let vol: Vec<f64> = (0..m.tets.len()).map(|t| m.tet_volume(t)).collect();
        let ones = vec![1.5; m.tets.len()];
        m.write_vtu_with(&p, &[("x_coord", &x)], &[("volume", &vol), ("e.2", &ones)])
            .unwrap();
        assert_eq!(TetMesh::read_vtu(&p).unwrap(), m);
        let text = std::fs::read_to_string(&p).unwrap();
        // Each extra array once, in its section, with every value in round-trip form.
        let body = |name: &str| {
            let tag = format!("<DataArray type=\"Float64\" Name=\"{name}\" format=\"ascii\">\n");
            assert_eq!(text.matches(&tag).count(), 1, "{name}");
            let at = text.find(&tag).unwrap() + tag.len();
            let end = at + text[at..].find("</DataArray>").unwrap();
            let values = text[at..end]
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .map(String::from)
                .collect::<Vec<_>>();
            (at, values)
        };
        let (at_x, got_x) = body("x_coord");
        assert_eq!(got_x, x.iter().map(|v| v.to_string()).collect::<Vec<_>>());
        let (at_v, got_v) = body("volume");
        assert_eq!(got_v, vol.iter().map(|v| v.to_string()).collect::<Vec<_>>());
        assert_eq!(body("e.2").1, vec!["1.5".to_string(); m.tets.len()]);
        let (pd, cd, pts) = (
            text.find("</PointData>").unwrap(),
            text.find("<CellData>").unwrap(),
            text.find("<Points>").unwrap(),
        );
        assert!(at_x < pd && cd < at_v && at_v < pts);

        // Without extras the output is write_vtu's, byte for byte.
        let (a, b) = (tmp("plain.vtu"), tmp("plain-with.vtu"));
        m.write_vtu(&a).unwrap();
        m.write_vtu_with(&b, &[], &[]).unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    }

    /// A deformed state with inverted cells is written with the rest mesh's surface flags and
    /// its own points; the same
    /// positions through `write_vtu_with` on a mesh built from them are refused (its topology
    /// check), which is why the deformed writer exists.
    #[test]
    fn a_deformed_state_with_inverted_cells_is_written() {
        let m = crate::ball(1.0, 0.5, 2).unwrap();
        let inner = (0..m.vertices.len())
            .min_by(|&a, &b| {
                let r = |i: usize| m.vertices[i].iter().map(|v| v * v).sum::<f64>();
                r(a).total_cmp(&r(b))
            })
            .unwrap();
        let mut x = m.vertices.clone();
        // The most central vertex pushed far outside: every cell around it inverts.
        x[inner] = [3.0, 0.0, 0.0];
        let bad = TetMesh {
            vertices: x.clone(),
            tets: m.tets.clone(),
        };
        assert!(bad.validate().is_err());
        let p = tmp("deformed-inverted.vtu");
        assert!(bad.write_vtu(&p).is_err());
        m.write_vtu_deformed(&p, &x, &[], &[]).unwrap();
        // The reader validates, so it refuses the inverted cells; the points are the deformed
        // ones, in order.
        assert!(matches!(
            TetMesh::read_vtu(&p),
            Err(Error::InvalidMesh { .. })
        ));
        let text = std::fs::read_to_string(&p).unwrap();
        let pts = &text[text.find("<Points>").unwrap()..text.find("</Points>").unwrap()];
        let lines: Vec<&str> = pts.lines().skip(2).take(x.len()).collect();
        for (l, q) in lines.iter().zip(&x) {
            assert_eq!(*l, format!("{} {} {}", q[0], q[1], q[2]));
        }
        let flags_rest = {
            let q = tmp("deformed-rest.vtu");
            m.write_vtu(&q).unwrap();
            let t = std::fs::read_to_string(&q).unwrap();
            t[..t.find("</PointData>").unwrap()].to_string()
        };
        assert_eq!(&text[..text.find("</PointData>").unwrap()], flags_rest);
        let inverted = (0..bad.tets.len())
            .filter(|&t| bad.tet_volume(t) <= 0.0)
            .count();
        assert!(inverted > 0);
        let short = vec![[0.0; 3]; 2];
        assert!(matches!(
            m.write_vtu_deformed(&p, &short, &[], &[]),
            Err(Error::InvalidParameter {
                name: "positions",
                ..
            })
        ));
        let mut nan = x.clone();
        nan[1][2] = f64::NAN;
        assert!(m.write_vtu_deformed(&p, &nan, &[], &[]).is_err());
    }

    #[test]
    fn vtu_with_rejects_bad_arrays() {
        let m = crate::ball(1.0, 0.5, 2).unwrap();
        let p = tmp("with-bad.vtu");
        let nv = vec![0.0; m.vertices.len()];
        let nc = vec![0.0; m.tets.len()];
        let short = vec![0.0; 3];
        let bad = |pd: &[(&str, &[f64])], cd: &[(&str, &[f64])]| match m
            .write_vtu_with(&p, pd, cd)
            .unwrap_err()
        {
            Error::InvalidParameter { name, value, .. } => (name, value),
            e => panic!("{e}"),
        };
        assert_eq!(bad(&[("a", &short)], &[]), ("point_data", 3.0));
        assert_eq!(bad(&[], &[("a", &nv)]), ("cell_data", nv.len() as f64));
        assert_eq!(bad(&[("a", &nv), ("a", &nv)], &[]), ("point_data", 1.0));
        assert_eq!(bad(&[("x\"y", &nv)], &[]), ("point_data", 0.0));
        assert_eq!(bad(&[("", &nv)], &[]), ("point_data", 0.0));
        assert_eq!(bad(&[("boundary", &nv)], &[]), ("point_data", 0.0));
        assert_eq!(
            bad(&[], &[("ok", &nc), ("surface", &nc)]),
            ("cell_data", 1.0)
        );
        assert!(!p.exists(), "nothing is written for rejected arrays");
    }

    #[test]
    fn msh_reads_gmsh_layout() {
        // A unit cube split into 5 tetrahedra, written as gmsh 4.1 does (entities, blocks by
        // entity, a boundary triangle block to ignore, node tags not starting at 1).
        let msh = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 0 1\n1 0 0 0 1 1 1 0 0\n$EndEntities\n\
$Nodes\n2 8 11 18\n3 1 0 4\n11\n12\n13\n14\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 1 0 4\n15\n16\n17\n18\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n$EndNodes\n\
$Elements\n2 6 1 6\n2 1 2 1\n1 11 12 13\n3 1 4 5\n2 11 12 13 15\n3 12 14 13 18\n4 12 15 16 18\n5 13 17 15 18\n6 12 13 15 18\n$EndElements\n";
        let p = tmp("cube.msh");
        std::fs::write(&p, msh).unwrap();
        let m = TetMesh::read_msh(&p).unwrap();
        assert_eq!(m.vertices.len(), 8);
        assert_eq!(m.tets.len(), 5);
        assert!((m.volume() - 1.0).abs() < 1e-15);
        assert_eq!(m.topology().unwrap().surface_euler_characteristic(), 2);
    }

    #[test]
    fn malformed_files_name_the_line() {
        let p = tmp("bad.msh");
        std::fs::write(&p, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 x\n").unwrap();
        let e = TetMesh::read_msh(&p).unwrap_err();
        assert!(matches!(e, Error::Parse { line: 12, .. }), "{e}");
        std::fs::write(&p, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n").unwrap();
        assert!(matches!(
            TetMesh::read_msh(&p).unwrap_err(),
            Error::Parse { line: 2, .. }
        ));
        // An inverted tetrahedron is rejected as a mesh error naming it.
        std::fs::write(&p, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 2 1 3 4\n$EndElements\n").unwrap();
        let e = TetMesh::read_msh(&p).unwrap_err().to_string();
        assert!(e.contains("tetrahedron 0") && e.contains("inverted"), "{e}");

        let m = crate::ball(1.0, 0.5, 1).unwrap();
        let v = tmp("bad.vtu");
        m.write_vtu(&v).unwrap();
        let text = std::fs::read_to_string(&v).unwrap();
        // Corrupt the first coordinate; find its line.
        let pts_at = text.find("NumberOfComponents").unwrap();
        let body = pts_at + text[pts_at..].find('\n').unwrap() + 1;
        let line = text[..body].matches('\n').count() + 1;
        let mut bad = text.clone();
        bad.replace_range(body..body + 1, "#");
        std::fs::write(&v, bad).unwrap();
        match TetMesh::read_vtu(&v).unwrap_err() {
            Error::Parse { line: l, .. } => assert_eq!(l, line),
            e => panic!("{e}"),
        }
        // Truncated file.
        std::fs::write(&v, &text[..text.len() / 2]).unwrap();
        assert!(matches!(
            TetMesh::read_vtu(&v).unwrap_err(),
            Error::Parse { .. }
        ));
        assert!(matches!(
            TetMesh::read_vtu(tmp("missing.vtu")).unwrap_err(),
            Error::Io { .. }
        ));
    }
}
