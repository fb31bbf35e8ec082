//! Fuzzing the file readers (a proptest harness on the stable toolchain): mutations of a real
//! gmsh 4.1 file and of our own VTU — bytes deleted, duplicated or overwritten with hostile
//! tokens (huge counts, negative and non-finite numbers, broken tags) — and arbitrary bytes.
//! Each input must give a mesh whose indices are in range, or an error; never a panic, and never
//! an allocation sized by a count the file has not shown it holds (a count of 10¹² nodes with
//! three lines of data is an error at once). `PROPTEST_CASES=20000 cargo test -p
//! elastocap-mesh --test it fuzz` runs a longer pass.

use elastocap_mesh::TetMesh;
use proptest::prelude::*;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

static CASE: AtomicUsize = AtomicUsize::new(0);

fn scratch(ext: &str) -> PathBuf {
    let k = CASE.fetch_add(1, Ordering::Relaxed);
    std::env::temp_dir().join(format!("elastocap-fuzz-{}-{k}.{ext}", std::process::id()))
}

fn gmsh_seed() -> Vec<u8> {
    std::fs::read(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/gmsh_ball_a0.6.msh"))
        .unwrap()
}

fn vtu_seed() -> Vec<u8> {
    let m = elastocap_mesh::ball(1.0, 0.6, 1).unwrap();
    let p = scratch("vtu");
    m.write_vtu(&p).unwrap();
    let b = std::fs::read(&p).unwrap();
    std::fs::remove_file(&p).unwrap();
    b
}

const TOKENS: &[&str] = &[
    "",
    "0",
    "-1",
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "4294967295",
    "18446744073709551615",
    "99999999999999999999999",
    "1000000000000",
    "<",
    ">",
    "\"",
    "</DataArray>",
    "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">",
    "$EndNodes",
    "$Elements",
    "\n",
    " ",
    "4.1 0 8",
];

/// One edit of the text.
#[derive(Debug, Clone)]
enum Edit {
    Delete { at: f64, len: usize },
    Duplicate { at: f64, len: usize },
    Replace { at: f64, len: usize, token: usize },
    Truncate { at: f64 },
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (0.0..1.0f64, 1usize..200).prop_map(|(at, len)| Edit::Delete { at, len }),
        (0.0..1.0f64, 1usize..400).prop_map(|(at, len)| Edit::Duplicate { at, len }),
        (0.0..1.0f64, 0usize..12, 0..TOKENS.len()).prop_map(|(at, len, token)| Edit::Replace {
            at,
            len,
            token
        }),
        (0.0..1.0f64).prop_map(|at| Edit::Truncate { at }),
    ]
}

fn apply(mut b: Vec<u8>, edits: &[Edit]) -> Vec<u8> {
    for e in edits {
        let n = b.len();
        let pos = |at: f64| ((at * n as f64) as usize).min(n);
        match *e {
            Edit::Delete { at, len } => {
                let p = pos(at);
                b.drain(p..(p + len).min(n));
            }
            Edit::Duplicate { at, len } => {
                let p = pos(at);
                let piece: Vec<u8> = b[p..(p + len).min(n)].to_vec();
                b.splice(p..p, piece);
            }
            Edit::Replace { at, len, token } => {
                let p = pos(at);
                b.splice(p..(p + len).min(n), TOKENS[token].bytes());
            }
            Edit::Truncate { at } => b.truncate(pos(at)),
        }
    }
    b
}

/// Reads `bytes` as `ext`; a mesh that comes back must be internally consistent.
fn check(bytes: &[u8], ext: &str) {
    let p = scratch(ext);
    std::fs::write(&p, bytes).unwrap();
    let r = if ext == "msh" {
        TetMesh::read_msh(&p)
    } else {
        TetMesh::read_vtu(&p)
    };
    std::fs::remove_file(&p).unwrap();
    if let Ok(m) = r {
        let n = m.vertices.len();
        for t in &m.tets {
            assert!(
                t.iter().all(|&i| i < n),
                "tet {t:?} indexes past {n} vertices"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(400),
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_gmsh_files_never_panic(edits in proptest::collection::vec(edit(), 1..6)) {
        check(&apply(gmsh_seed(), &edits), "msh");
    }

    #[test]
    fn mutated_vtu_files_never_panic(edits in proptest::collection::vec(edit(), 1..6)) {
        check(&apply(vtu_seed(), &edits), "vtu");
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..2000)) {
        check(&bytes, "msh");
        check(&bytes, "vtu");
    }
}

/// Counts far beyond the data are refused before anything of that size is allocated (this
/// would abort the test process with an out-of-memory error otherwise).
#[test]
fn huge_declared_counts_are_errors_not_allocations() {
    let msh = String::from_utf8(gmsh_seed()).unwrap();
    let i = msh.find("$Nodes\n").unwrap() + "$Nodes\n".len();
    let line_end = i + msh[i..].find('\n').unwrap();
    let mut f: Vec<&str> = msh[i..line_end].split_whitespace().collect();
    f[1] = "1000000000000000";
    let hostile = format!("{}{}{}", &msh[..i], f.join(" "), &msh[line_end..]);
    let p = scratch("msh");
    std::fs::write(&p, hostile).unwrap();
    let r = TetMesh::read_msh(&p);
    std::fs::remove_file(&p).unwrap();
    assert!(r.is_err(), "a count of 10^15 nodes must be refused");

    let vtu = String::from_utf8(vtu_seed()).unwrap();
    let hostile = regex_free_replace(&vtu, "NumberOfPoints=\"", "1000000000000000");
    let p = scratch("vtu");
    std::fs::write(&p, hostile).unwrap();
    let r = TetMesh::read_vtu(&p);
    std::fs::remove_file(&p).unwrap();
    assert!(r.is_err(), "NumberOfPoints = 10^15 must be refused");
}

/// Replaces the value after `key` (up to the next `"`) with `value`.
fn regex_free_replace(s: &str, key: &str, value: &str) -> String {
    let i = s.find(key).unwrap() + key.len();
    let j = i + s[i..].find('"').unwrap();
    format!("{}{value}{}", &s[..i], &s[j..])
}
