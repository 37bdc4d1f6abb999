//! The library's layering (issue 19 item 4): the README's layer list is
//! the rule, and the `crate::` paths of every source file are checked
//! against it. A folder (`optimize/`, `report/`, ...) counts as one module;
//! the binary (`src/main.rs`, `src/cli/`) is not part of the library.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Largest number of lines of code (neither blank nor only a comment) in
/// one source file.
const MAX_LINES_OF_CODE: usize = 800;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The modules of `src/lib.rs`, in its order.
fn library_modules() -> Vec<String> {
    let lib = std::fs::read_to_string(root().join("src/lib.rs")).unwrap();
    lib.lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|m| m.trim_end_matches(';').trim().to_string())
        .collect()
}

/// The README's layer list: each module's rank (a layer may import only
/// lower ranks, or its own).
fn layers() -> BTreeMap<String, usize> {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = readme
        .find("Library layout (`src/`)")
        .expect("README has the library layout");
    let block = &readme[start..];
    let open = block.find("```text\n").expect("the layout's text block") + 8;
    let close = open + block[open..].find("```").expect("the block ends");
    let mut ranks = BTreeMap::new();
    let mut rank = 0;
    for line in block[open..close].lines() {
        let continued = line.starts_with(' ');
        // The modules end where the description begins (three spaces).
        let names = line.trim_start().split("   ").next().unwrap_or("");
        for (k, segment) in names.split("->").enumerate() {
            if !(continued && k == 0) {
                rank += 1;
            }
            for m in segment.split(',') {
                let m = m.trim().trim_end_matches('/');
                if !m.is_empty() {
                    assert!(
                        ranks.insert(m.to_string(), rank).is_none(),
                        "README lists `{m}` twice"
                    );
                }
            }
        }
    }
    ranks
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The source without its comments (line comments and doc comments: an
/// intra-doc link is not an import).
fn code_of(text: &str) -> String {
    text.lines()
        .map(|l| l.find("//").map_or(l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The library modules that `code` names by a `crate::` path, including
/// the groups of `use crate::{a, b::c}`.
fn referenced(code: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + 7..];
        let group = rest.strip_prefix('{');
        let names: Vec<&str> = match group {
            Some(g) => top_level_items(g)
                .into_iter()
                .map(|s| s.trim().split("::").next().unwrap_or(""))
                .collect(),
            None => vec![
                rest.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .next()
                    .unwrap_or(""),
            ],
        };
        for n in names {
            let n = n.trim();
            if modules.contains(n) {
                out.insert(n.to_string());
            }
        }
    }
    out
}

/// The items of a `{...}` group that starts `g` (after its `{`), split at
/// its own commas, not at those of nested groups.
fn top_level_items(g: &str) -> Vec<&str> {
    let (mut depth, mut from, mut out) = (0usize, 0, Vec::new());
    for (i, c) in g.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => {
                out.push(&g[from..i]);
                return out;
            }
            '}' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&g[from..i]);
                from = i + 1;
            }
            _ => {}
        }
    }
    out.push(&g[from..]);
    out
}

/// Module -> the modules it imports, from every file of the library.
fn import_graph() -> BTreeMap<String, BTreeSet<String>> {
    let modules: BTreeSet<String> = library_modules().into_iter().collect();
    let mut files = Vec::new();
    sources(&root().join("src"), &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(root().join("src")).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if !modules.contains(&top) {
            continue; // lib.rs, main.rs, cli/
        }
        let code = code_of(&std::fs::read_to_string(&f).unwrap());
        let refs = referenced(&code, &modules);
        graph
            .entry(top.clone())
            .or_default()
            .extend(refs.into_iter().filter(|m| *m != top));
    }
    graph
}

/// The reader of the README's list and of the `use` lines sees what they
/// say (a known list, a known group import), so the rules below test
/// something.
#[test]
fn the_layer_reader_reads_lists_and_groups() {
    let ranks = layers();
    assert!(ranks["kinematics"] < ranks["dynamics"]);
    assert!(ranks["dynamics"] < ranks["opspace"]);
    assert_eq!(ranks["physical"], ranks["exact"]);
    assert_eq!(ranks["optimize"], ranks["export"], "a continued line");
    assert!(ranks["spec"] < ranks["optimize"]);
    let modules: BTreeSet<String> = ["model", "sizing", "report", "io"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let code = code_of(
        "use crate::{model::{CasterParams, report}, sizing};\nlet x = crate::io::write(p); // crate::report\n",
    );
    let found: Vec<String> = referenced(&code, &modules).into_iter().collect();
    assert_eq!(found, ["io", "model", "sizing"]);
}

/// Every library module is in the README's list, and the list names no
/// module that does not exist.
#[test]
fn every_module_has_its_layer() {
    let ranks = layers();
    let modules = library_modules();
    for m in &modules {
        assert!(
            ranks.contains_key(m),
            "src/lib.rs has `{m}`, the README's layer list does not"
        );
    }
    for m in ranks.keys() {
        assert!(
            modules.contains(m),
            "the README's layer list has `{m}`, src/lib.rs does not"
        );
    }
}

/// No module imports from a layer below its own.
#[test]
fn no_import_goes_up_a_layer() {
    let ranks = layers();
    let mut wrong = Vec::new();
    for (m, deps) in import_graph() {
        for d in deps {
            if ranks[&d] > ranks[&m] {
                wrong.push(format!("{m} imports {d}"));
            }
        }
    }
    assert!(wrong.is_empty(), "imports against the layers: {wrong:?}");
}

/// The module graph has no cycle (modules of one layer may import each
/// other, but not both ways round).
#[test]
fn the_module_graph_has_no_cycle() {
    let graph = import_graph();
    // Depth-first search with colours: 1 on the path, 2 done.
    fn visit(
        m: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        colour: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match colour.get(m) {
            Some(2) => return None,
            Some(1) => {
                let i = path.iter().position(|p| p == m).unwrap();
                let mut cycle = path[i..].to_vec();
                cycle.push(m.to_string());
                return Some(cycle);
            }
            _ => {}
        }
        colour.insert(m.to_string(), 1);
        path.push(m.to_string());
        for d in g.get(m).into_iter().flatten() {
            if let Some(c) = visit(d, g, colour, path) {
                return Some(c);
            }
        }
        path.pop();
        colour.insert(m.to_string(), 2);
        None
    }
    let mut colour = BTreeMap::new();
    for m in graph.keys() {
        let cycle = visit(m, &graph, &mut colour, &mut Vec::new());
        assert!(
            cycle.is_none(),
            "import cycle: {}",
            cycle.unwrap().join(" -> ")
        );
    }
}

/// No source file (library or binary) is over [`MAX_LINES_OF_CODE`] lines
/// of code.
#[test]
fn no_source_file_is_over_800_lines_of_code() {
    let mut files = Vec::new();
    sources(&root().join("src"), &mut files);
    let mut long = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let n = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with("//"))
            .count();
        if n > MAX_LINES_OF_CODE {
            long.push(format!("{} ({n})", f.display()));
        }
    }
    assert!(
        long.is_empty(),
        "over {MAX_LINES_OF_CODE} lines of code: {long:?}"
    );
}
