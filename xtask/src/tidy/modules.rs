//! The module-cycle rule: no two modules of a crate depend on each other, directly or through
//! others.
//!
//! Each target of each workspace package (library, binaries, tests, examples, benches) is read
//! from its root file along its `mod name;` declarations (`#[path]` honoured). A module
//! depends on another where its file names it: `crate::a::b`, `super::x`, `self::x` in `use`
//! trees and in paths anywhere in the code (comments and strings are skipped), a name
//! re-exported by a `use` being followed to the module it comes from. Dependencies are
//! compared between siblings: an edge from `a::x` to `b::y` is one from `a` to `b` among the
//! children of the crate root; an edge between a module and its own ancestor does not count
//! (a parent declares and re-exports its children, a child uses its parent's items). A cycle
//! among the children of one module is a violation, named with one path per edge.
//!
//! Not seen: names brought in by glob imports (`use a::*`) and macros, so the rule can miss a
//! cycle but never invents one.

use std::collections::{BTreeMap, BTreeSet};

/// Cycles kept until their owners break them: package, the parent module (`""` for the crate
/// root), the modules of the cycle (sorted, comma-separated), why. An entry that no longer
/// matches a cycle is itself a violation, so the list only shrinks.
pub const ALLOW: &[(&str, &str, &str, &str)] = &[];

/// A cycle among the children of `parent`, with its message.
#[derive(Clone, Debug)]
pub struct Cycle {
    /// The module whose children form the cycle (empty: the crate root).
    pub parent: Vec<String>,
    /// The modules of the cycle, sorted.
    pub members: Vec<String>,
    /// What to print.
    pub message: String,
}
use std::path::{Path, PathBuf};

/// One token of Rust source, comments dropped, literals opaque.
#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Ident(String),
    /// A string literal's contents (for `#[path = "..."]`).
    Str(String),
    /// `::`
    Sep,
    Punct(char),
}

/// The tokens of `src` with their 1-based lines.
fn lex(src: &str) -> Vec<(Tok, usize)> {
    let c: Vec<char> = src.chars().collect();
    let (mut i, mut line) = (0, 1);
    let mut out = Vec::new();
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && at(i + 1) == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
        } else if ch == '"'
            || ((ch == 'r' || ch == 'b') && (at(i + 1) == '"' || at(i + 1) == '#'))
            || (ch == 'b' && at(i + 1) == 'r' && (at(i + 2) == '"' || at(i + 2) == '#'))
        {
            // (Raw) (byte) string: count the hashes, find the matching close.
            let start_line = line;
            let mut j = i;
            let raw = c[j] == 'r' || (c[j] == 'b' && at(j + 1) == 'r');
            while c[j] != '"' && c[j] != '#' {
                j += 1;
            }
            let mut hashes = 0;
            while at(j) == '#' {
                hashes += 1;
                j += 1;
            }
            if at(j) != '"' {
                // `r#ident` (raw identifier) or `b'x'`-like: an identifier after all.
                out.push((Tok::Ident(c[i].to_string()), line));
                i += 1;
                continue;
            }
            j += 1;
            let mut s = String::new();
            loop {
                if j >= c.len() {
                    break;
                }
                if !raw && c[j] == '\\' {
                    s.push(c[j]);
                    s.push(at(j + 1));
                    if at(j + 1) == '\n' {
                        line += 1;
                    }
                    j += 2;
                    continue;
                }
                if c[j] == '"' && (0..hashes).all(|k| at(j + 1 + k) == '#') {
                    j += 1 + hashes;
                    break;
                }
                if c[j] == '\n' {
                    line += 1;
                }
                s.push(c[j]);
                j += 1;
            }
            out.push((Tok::Str(s), start_line));
            i = j;
        } else if ch == '\'' {
            // A char literal ('x', '\n', '\u{..}') or a lifetime ('a).
            if at(i + 1) == '\\' {
                let mut j = i + 2;
                while j < c.len() && c[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                i += 1;
            }
        } else if ch.is_alphabetic() || ch == '_' {
            let mut j = i;
            while j < c.len() && (c[j].is_alphanumeric() || c[j] == '_') {
                j += 1;
            }
            out.push((Tok::Ident(c[i..j].iter().collect()), line));
            i = j;
        } else if ch.is_ascii_digit() {
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_' || c[i] == '.') {
                if c[i] == '.' && !at(i + 1).is_ascii_digit() {
                    break;
                }
                i += 1;
            }
        } else if ch == ':' && at(i + 1) == ':' {
            out.push((Tok::Sep, line));
            i += 2;
        } else {
            out.push((Tok::Punct(ch), line));
            i += 1;
        }
    }
    out
}

/// A `use` binding: the name it brings into scope (`None` for a glob) and the path it names.
#[derive(Clone, Debug)]
struct Binding {
    name: Option<String>,
    path: Vec<String>,
}

/// What one file declares and names.
#[derive(Debug, Default)]
struct FileFacts {
    /// `mod name;` declarations with their `#[path]`, if any.
    mods: Vec<(String, Option<String>)>,
    /// `use` bindings at the file's own level (not inside inline modules).
    uses: Vec<Binding>,
    /// Paths named (in `use` trees and code), with the line and the inline-module depth.
    refs: Vec<(Vec<String>, usize, usize)>,
}

fn ident(t: Option<&(Tok, usize)>) -> Option<&str> {
    match t {
        Some((Tok::Ident(s), _)) => Some(s),
        _ => None,
    }
}

/// Parses a use tree at `toks[*i..]` under `prefix`, appending its bindings.
fn use_tree(toks: &[(Tok, usize)], i: &mut usize, prefix: &[String], out: &mut Vec<Binding>) {
    let mut path = prefix.to_vec();
    loop {
        match toks.get(*i).map(|t| &t.0) {
            Some(Tok::Ident(s)) if s != "as" => {
                path.push(s.clone());
                *i += 1;
                if toks.get(*i).map(|t| &t.0) == Some(&Tok::Sep) {
                    *i += 1;
                    continue;
                }
                let mut name = path.last().cloned();
                if ident(toks.get(*i)) == Some("as") {
                    name = ident(toks.get(*i + 1)).map(str::to_string);
                    *i += 2;
                }
                if name.as_deref() == Some("self") {
                    path.pop();
                    name = path.last().cloned();
                }
                out.push(Binding { name, path });
                return;
            }
            Some(Tok::Punct('*')) => {
                *i += 1;
                out.push(Binding { name: None, path });
                return;
            }
            Some(Tok::Punct('{')) => {
                *i += 1;
                loop {
                    match toks.get(*i).map(|t| &t.0) {
                        Some(Tok::Punct('}')) | None => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Punct(',')) => *i += 1,
                        _ => {
                            let before = *i;
                            use_tree(toks, i, &path, out);
                            if *i == before {
                                *i += 1;
                            }
                        }
                    }
                }
            }
            _ => return,
        }
    }
}

fn facts(src: &str) -> FileFacts {
    let toks = lex(src);
    let mut f = FileFacts::default();
    // Brace depth at which each open inline module started.
    let mut inline: Vec<usize> = Vec::new();
    let mut depth = 0usize;
    let mut path_attr: Option<String> = None;
    let mut i = 0;
    while i < toks.len() {
        let line = toks[i].1;
        match &toks[i].0 {
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                depth = depth.saturating_sub(1);
                if inline.last() == Some(&depth) {
                    inline.pop();
                }
            }
            Tok::Punct('#') => {
                // #[path = "..."]
                if let (Some((Tok::Punct('['), _)), Some("path"), Some((Tok::Str(p), _))) =
                    (toks.get(i + 1), ident(toks.get(i + 2)), toks.get(i + 4))
                {
                    path_attr = Some(p.clone());
                }
            }
            Tok::Ident(k) if k == "mod" => {
                if let Some(name) = ident(toks.get(i + 1)) {
                    match toks.get(i + 2).map(|t| &t.0) {
                        Some(Tok::Punct(';')) if inline.is_empty() => {
                            f.mods.push((name.to_string(), path_attr.take()));
                        }
                        Some(Tok::Punct('{')) => {
                            inline.push(depth);
                            depth += 1;
                            i += 3;
                            path_attr = None;
                            continue;
                        }
                        _ => {}
                    }
                }
            }
            Tok::Ident(k) if k == "use" => {
                let mut j = i + 1;
                let mut b = Vec::new();
                use_tree(&toks, &mut j, &[], &mut b);
                for x in &b {
                    f.refs.push((x.path.clone(), line, inline.len()));
                }
                if inline.is_empty() {
                    f.uses.extend(b);
                }
                i = j;
                continue;
            }
            Tok::Ident(k) if k == "crate" || k == "super" || k == "self" => {
                // A path in code: `crate::a::b`, `super::super::x`, ...
                let prev_sep = i > 0 && toks[i - 1].0 == Tok::Sep;
                if !prev_sep && toks.get(i + 1).map(|t| &t.0) == Some(&Tok::Sep) {
                    let mut p = vec![k.clone()];
                    let mut j = i + 1;
                    while toks.get(j).map(|t| &t.0) == Some(&Tok::Sep) {
                        match ident(toks.get(j + 1)) {
                            Some(s) => {
                                p.push(s.to_string());
                                j += 2;
                            }
                            None => break,
                        }
                    }
                    f.refs.push((p, line, inline.len()));
                    i = j;
                    continue;
                }
            }
            _ => {}
        }
        // A `#[path]` belongs to the next item only.
        if matches!(
            toks[i].0,
            Tok::Punct(';') | Tok::Punct('{') | Tok::Punct('}')
        ) {
            path_attr = None;
        }
        i += 1;
    }
    f
}

/// A crate's modules: path from the root → (file, facts, children).
struct Tree {
    modules: BTreeMap<Vec<String>, (PathBuf, FileFacts)>,
}

impl Tree {
    fn read(root: &Path) -> Tree {
        let mut modules = BTreeMap::new();
        let mut todo = vec![(Vec::<String>::new(), root.to_path_buf(), true)];
        while let Some((path, file, mod_rs)) = todo.pop() {
            let Ok(src) = std::fs::read_to_string(&file) else {
                continue;
            };
            let f = facts(&src);
            let dir = file.parent().unwrap_or(Path::new(".")).to_path_buf();
            let own = if mod_rs {
                dir.clone()
            } else {
                dir.join(file.file_stem().unwrap_or_default())
            };
            for (name, attr) in &f.mods {
                let mut p = path.clone();
                p.push(name.clone());
                let (child, child_mod_rs) = match attr {
                    Some(a) => (dir.join(a), true),
                    None if own.join(format!("{name}.rs")).exists() => {
                        (own.join(format!("{name}.rs")), false)
                    }
                    None => (own.join(name).join("mod.rs"), true),
                };
                todo.push((p, child, child_mod_rs));
            }
            modules.insert(path, (file, f));
        }
        Tree { modules }
    }

    fn is_module(&self, p: &[String]) -> bool {
        self.modules.contains_key(p)
    }

    /// The module a path named in module `m` (inside `inline` inline modules) leads to.
    fn resolve(
        &self,
        m: &[String],
        path: &[String],
        inline: usize,
        budget: u8,
    ) -> Option<Vec<String>> {
        let first = path.first()?;
        let (mut cur, rest): (Vec<String>, &[String]) = match first.as_str() {
            "crate" => (Vec::new(), &path[1..]),
            "self" => (m.to_vec(), &path[1..]),
            "super" => {
                let k = path.iter().take_while(|s| *s == "super").count();
                if k <= inline {
                    return None;
                }
                let up = k - inline;
                if up > m.len() {
                    return None;
                }
                (m[..m.len() - up].to_vec(), &path[k..])
            }
            // A child module named bare (`pub use child::Item;` in a parent).
            _ if self.is_module(&[m, &path[..1]].concat()) => (m.to_vec(), path),
            _ => return None,
        };
        for seg in rest {
            let mut next = cur.clone();
            next.push(seg.clone());
            if self.is_module(&next) {
                cur = next;
                continue;
            }
            // An item of `cur`: follow a `use` that re-exports it.
            if budget > 0
                && let Some((_, f)) = self.modules.get(&cur)
                && let Some(b) = f
                    .uses
                    .iter()
                    .find(|b| b.name.as_deref() == Some(seg.as_str()))
                && let Some(t) = self.resolve(&cur, &b.path, 0, budget - 1)
            {
                return Some(t);
            }
            return Some(cur);
        }
        Some(cur)
    }
}

/// The module cycles of the crate rooted at `root` (named `krate` in the messages); `show`
/// turns a file into the path printed.
pub fn cycles(krate: &str, root: &Path, show: &dyn Fn(&Path) -> String) -> Vec<Cycle> {
    let tree = Tree::read(root);
    // Sibling edges: (parent, from, to) → an example (file, line, path).
    let mut edges: BTreeMap<(Vec<String>, String, String), String> = BTreeMap::new();
    for (m, (file, f)) in &tree.modules {
        for (path, line, inline) in &f.refs {
            let Some(t) = tree.resolve(m, path, *inline, 8) else {
                continue;
            };
            let common = m.iter().zip(&t).take_while(|(a, b)| a == b).count();
            if common == m.len() || common == t.len() {
                continue;
            }
            let key = (m[..common].to_vec(), m[common].clone(), t[common].clone());
            edges
                .entry(key)
                .or_insert_with(|| format!("{}:{line}: {}", show(file), path.join("::")));
        }
    }
    let mut by_parent: BTreeMap<Vec<String>, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for (p, a, b) in edges.keys() {
        by_parent
            .entry(p.clone())
            .or_default()
            .entry(a.clone())
            .or_default()
            .insert(b.clone());
    }
    let mut out = Vec::new();
    for (parent, graph) in &by_parent {
        for scc in strongly_connected(graph) {
            if scc.len() < 2 {
                continue;
            }
            let members: BTreeSet<&String> = scc.iter().collect();
            let via: Vec<String> = edges
                .iter()
                .filter(|((p, a, b), _)| p == parent && members.contains(a) && members.contains(b))
                .map(|((_, a, b), ex)| format!("{a} -> {b} ({ex})"))
                .collect();
            let within = if parent.is_empty() {
                String::from("the crate root")
            } else {
                format!("`{}`", parent.join("::"))
            };
            out.push(Cycle {
                parent: parent.clone(),
                message: format!(
                    "{krate}: module cycle among the children of {within}: {}; via {}",
                    scc.join(", "),
                    via.join("; ")
                ),
                members: scc,
            });
        }
    }
    out
}

/// Tarjan's strongly connected components of `g`, each sorted.
fn strongly_connected(g: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct S<'a> {
        g: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut S<'a>, v: &'a str) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on.insert(v);
        let g = s.g;
        for w in g.get(v).into_iter().flatten() {
            if !s.index.contains_key(w.as_str()) {
                visit(s, w);
                let lw = s.low[w.as_str()];
                let lv = s.low[v];
                s.low.insert(v, lv.min(lw));
            } else if s.on.contains(w.as_str()) {
                let iw = s.index[w.as_str()];
                let lv = s.low[v];
                s.low.insert(v, lv.min(iw));
            }
        }
        if s.low[v] == s.index[v] {
            let mut c = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on.remove(w);
                c.push(w.to_string());
                if w == v {
                    break;
                }
            }
            c.sort();
            s.out.push(c);
        }
    }
    let mut s = S {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    let nodes: BTreeSet<&str> = g
        .iter()
        .flat_map(|(a, bs)| std::iter::once(a.as_str()).chain(bs.iter().map(String::as_str)))
        .collect();
    for v in nodes {
        if !s.index.contains_key(v) {
            visit(&mut s, v);
        }
    }
    s.out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A crate in a temporary directory from `(relative path, source)` pairs.
    fn krate(name: &str, files: &[(&str, &str)]) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("tidy-modules-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        for (p, src) in files {
            let f = dir.join(p);
            std::fs::create_dir_all(f.parent().unwrap()).unwrap();
            std::fs::write(f, src).unwrap();
        }
        dir
    }

    fn check(name: &str, files: &[(&str, &str)]) -> Vec<String> {
        let dir = krate(name, files);
        let v = cycles(name, &dir.join("lib.rs"), &|p| p.display().to_string());
        let _ = std::fs::remove_dir_all(&dir);
        v.into_iter().map(|c| c.message).collect()
    }

    #[test]
    fn a_cycle_through_a_re_export_is_found() {
        // critical uses phase::psi; phase uses the root's re-export of critical's function:
        // the shape crate's cycle before the split.
        let v = check(
            "reexport",
            &[
                (
                    "lib.rs",
                    "mod critical;\nmod phase;\npub use critical::critical_point_along;\n",
                ),
                (
                    "critical.rs",
                    "pub fn critical_point_along() { crate::phase::psi(); }\n",
                ),
                (
                    "phase.rs",
                    "use crate::critical_point_along;\npub(crate) fn psi() {}\n",
                ),
            ],
        );
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].contains("critical, phase"), "{}", v[0]);
        assert!(v[0].contains("critical -> phase") && v[0].contains("phase -> critical"));
    }

    #[test]
    fn parents_children_comments_strings_and_tests_do_not_count() {
        let v = check(
            "clean",
            &[
                (
                    "lib.rs",
                    "mod a;\nmod b;\npub use a::A;\n// crate::b::x in a comment\n",
                ),
                (
                    "a.rs",
                    "mod inner;\npub struct A;\nfn f() { let _ = \"crate::b::y\"; inner::g(); }\n\
                     #[cfg(test)]\nmod tests {\n    use super::*;\n}\n",
                ),
                ("a/inner.rs", "use super::A;\npub fn g() { crate::a::A; }\n"),
                (
                    "b.rs",
                    "use crate::a::A;\n/* crate::a::{x, y} */ pub fn y() {}\n",
                ),
            ],
        );
        // b → a only: a names b in a comment and a string, its test module names a itself.
        assert!(v.is_empty(), "{v:?}");
        // An edge from a's test module counts like any other: then a and b are a cycle.
        let v = check(
            "tests",
            &[
                ("lib.rs", "mod a;\nmod b;\n"),
                (
                    "a.rs",
                    "#[cfg(test)]\nmod tests {\n    use super::super::b::y;\n}\n",
                ),
                ("b.rs", "pub fn y() { crate::a::f(); }\n"),
            ],
        );
        assert_eq!(v.len(), 1, "{v:?}");
    }

    #[test]
    fn one_way_dependencies_are_fine_and_nested_cycles_are_found() {
        let v = check(
            "nested",
            &[
                ("lib.rs", "mod p;\nmod q;\n"),
                ("q.rs", "use crate::p::x::X;\n"),
                ("p/mod.rs", "mod x;\nmod y;\n"),
                ("p/x.rs", "pub struct X;\nuse super::y::{self, Y};\n"),
                ("p/y.rs", "pub struct Y;\nfn f() { super::x::X; }\n"),
            ],
        );
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].contains("children of `p`: x, y"), "{}", v[0]);
    }

    #[test]
    fn lexer_skips_literals_and_lifetimes() {
        let t = lex("fn f<'a>(x: &'a str) -> char { let _ = r#\"crate::a\"#; '\\'' }");
        assert!(!t.iter().any(|(k, _)| *k == Tok::Ident("crate".into())));
        assert!(t.contains(&(Tok::Str("crate::a".into()), 1)));
    }
}
