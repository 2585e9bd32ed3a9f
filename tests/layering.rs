//! The layout as a check, not a comment (issue 21): read every module of `src/` as text,
//! resolve its `crate::` / `super::` paths to the files they name, and fail when
//! - a core module names an adapter (`ros`, `bag`, `cli`) or a middleware or storage crate
//!   (ros2-client, RustDDS, mcap, rusqlite),
//! - a core folder imports from a folder above it in the layering of `src/lib.rs`,
//! - two files import from each other, directly or through others (an import circle).
//!
//! Code under `#[cfg(test)]` is left out: a unit test may use what it likes.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The core's folders (and root modules), each with the ones it may import from.
const CORE: &[(&str, &[&str])] = &[
    ("rng", &[]),
    ("world", &["rng"]),
    ("pathfinder", &["rng", "world"]),
    ("baselines", &["rng", "world", "pathfinder"]),
    ("training", &["rng", "world", "pathfinder"]),
    ("robot", &["rng", "world"]),
    ("figures", &["world"]),
    (
        "experiments",
        &[
            "rng",
            "world",
            "pathfinder",
            "baselines",
            "training",
            "robot",
            "figures",
        ],
    ),
];

/// Crates that only the adapters may use.
const ADAPTER_CRATES: &[&str] = &["ros2_client", "rustdds", "mcap", "rusqlite"];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("src/ is readable") {
            let p = e.expect("a directory entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The module path of a file: src/a/b.rs and src/a/b/mod.rs are ["a", "b"]; lib.rs and
/// main.rs are [].
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src()).expect("a file under src/");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|s| s.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

/// The text of a file without its `#[cfg(test)]` items (from the attribute to the end of
/// the item's braces) and without comments.
fn code_of(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..i]);
        let after = &rest[i..];
        let Some(open) = after.find(['{', ';']) else {
            rest = "";
            break;
        };
        if after.as_bytes()[open] == b';' {
            rest = &after[open + 1..];
            continue;
        }
        let mut depth = 0usize;
        let mut end = after.len();
        for (j, c) in after[open..].char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + j + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The paths a file names: every `use` tree expanded, and every `crate::…` / `super::…`
/// path in its code, as segments.
fn paths_in(code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = find_use(rest) {
        let after = &rest[i + 4..];
        let end = after.find(';').unwrap_or(after.len());
        expand(&tidy(&after[..end]), &mut out);
        rest = &after[end..];
    }
    let bytes = code.as_bytes();
    for start in ["crate::", "super::"] {
        for (i, _) in code.match_indices(start) {
            if i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_') {
                continue;
            }
            let path: String = code[i..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            out.push(segments(&path));
        }
    }
    out
}

/// Where a `use` statement starts (a `use` keyword at the start of a line, after `pub` or
/// `pub(…)`).
fn find_use(text: &str) -> Option<usize> {
    let mut at = 0;
    while let Some(i) = text[at..].find("use ") {
        let j = at + i;
        let line_start = text[..j].rfind('\n').map_or(0, |n| n + 1);
        let before = text[line_start..j].trim();
        if before.is_empty() || before.starts_with("pub") {
            return Some(j);
        }
        at = j + 4;
    }
    None
}

/// A `use` tree on one line, spaces only around `as`.
fn tidy(tree: &str) -> String {
    let mut t = tree.split_whitespace().collect::<Vec<_>>().join(" ");
    for (from, to) in [(":: ", "::"), (" ::", "::"), ("{ ", "{"), (" {", "{")] {
        t = t.replace(from, to);
    }
    for (from, to) in [(" }", "}"), ("} ", "}"), (", ", ","), (" ,", ",")] {
        t = t.replace(from, to);
    }
    t
}

fn segments(path: &str) -> Vec<String> {
    path.split("::")
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .collect()
}

/// Expands `a::b::{c, d::{e, f}}` into a::b::c, a::b::d::e, a::b::d::f.
fn expand(tree: &str, out: &mut Vec<Vec<String>>) {
    let Some(open) = tree.find('{') else {
        let path = tree.split(" as ").next().unwrap_or(tree);
        out.push(segments(path));
        return;
    };
    let prefix = &tree[..open];
    let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
    let mut depth = 0;
    let mut item = String::new();
    let mut items = Vec::new();
    for c in inner.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(std::mem::take(&mut item));
                continue;
            }
            _ => {}
        }
        item.push(c);
    }
    items.push(item);
    for it in items.iter().filter(|s| !s.is_empty()) {
        expand(&format!("{prefix}{it}"), out);
    }
}

/// The crate's modules: module path → file.
fn modules() -> BTreeMap<Vec<String>, PathBuf> {
    rust_files(&src())
        .into_iter()
        .filter(|f| !f.ends_with("main.rs"))
        .map(|f| (module_of(&f), f))
        .collect()
}

/// The module a path names, read from `from`: the longest prefix that is a module.
fn resolve(
    from: &[String],
    path: &[String],
    mods: &BTreeMap<Vec<String>, PathBuf>,
) -> Option<Vec<String>> {
    let mut abs: Vec<String> = match path.first().map(String::as_str) {
        Some("crate") => Vec::new(),
        Some("super") => from[..from.len().saturating_sub(1)].to_vec(),
        Some("self") => from.to_vec(),
        _ => return None,
    };
    for seg in &path[1..] {
        match seg.as_str() {
            "super" => {
                abs.pop();
            }
            "self" => {}
            s => abs.push(s.to_string()),
        }
    }
    (1..=abs.len())
        .rev()
        .map(|n| abs[..n].to_vec())
        .find(|m| mods.contains_key(m))
}

/// module → the modules it imports (itself and the crate root left out).
fn import_graph() -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let mods = modules();
    let mut graph = BTreeMap::new();
    for (m, file) in &mods {
        let text = std::fs::read_to_string(file).expect("a readable source file");
        let to: BTreeSet<Vec<String>> = paths_in(&code_of(&text))
            .iter()
            .filter_map(|p| resolve(m, p, &mods))
            .filter(|t| t != m && !t.is_empty())
            // A module's own children are its parts, not its peers (mod.rs declares them).
            .filter(|t| !(t.len() > m.len() && t.starts_with(m)))
            .collect();
        graph.insert(m.clone(), to);
    }
    graph
}

fn top(m: &[String]) -> &str {
    m.first().map_or("", String::as_str)
}

#[test]
fn the_core_never_names_an_adapter_or_a_middleware_crate() {
    let mut bad = Vec::new();
    for (m, file) in modules() {
        if !CORE.iter().any(|(c, _)| *c == top(&m)) {
            continue;
        }
        let code = code_of(&std::fs::read_to_string(&file).expect("readable"));
        for krate in ADAPTER_CRATES {
            if code.contains(&format!("{krate}::")) {
                bad.push(format!("{}: {krate}", file.display()));
            }
        }
        for p in paths_in(&code) {
            if p.first().is_some_and(|s| s == "crate")
                && p.get(1)
                    .is_some_and(|s| ["ros", "bag", "cli"].contains(&s.as_str()))
            {
                bad.push(format!("{}: {}", file.display(), p.join("::")));
            }
        }
    }
    assert!(bad.is_empty(), "core modules naming adapters: {bad:#?}");
}

#[test]
fn each_core_folder_imports_only_from_the_folders_below_it() {
    let mut bad = Vec::new();
    for (m, to) in import_graph() {
        let Some((_, allowed)) = CORE.iter().find(|(c, _)| *c == top(&m)) else {
            continue;
        };
        for t in to {
            if top(&t) != top(&m) && !allowed.contains(&top(&t)) {
                bad.push(format!("{} -> {}", m.join("::"), t.join("::")));
            }
        }
    }
    assert!(bad.is_empty(), "imports against the layering: {bad:#?}");
}

#[test]
fn no_import_circle() {
    let graph = import_graph();
    let circles = strongly_connected(&graph);
    let named: Vec<String> = circles
        .iter()
        .map(|c| {
            c.iter()
                .map(|m| m.join("::"))
                .collect::<Vec<_>>()
                .join(" <-> ")
        })
        .collect();
    assert!(named.is_empty(), "import circles: {named:#?}");
}

/// The components of more than one module (Tarjan's algorithm).
fn strongly_connected(g: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Vec<Vec<Vec<String>>> {
    struct T<'a> {
        g: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        index: BTreeMap<&'a Vec<String>, usize>,
        low: BTreeMap<&'a Vec<String>, usize>,
        stack: Vec<&'a Vec<String>>,
        on: BTreeSet<&'a Vec<String>>,
        out: Vec<Vec<Vec<String>>>,
    }
    impl<'a> T<'a> {
        fn visit(&mut self, v: &'a Vec<String>) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            self.on.insert(v);
            for w in self.g.get(v).into_iter().flatten() {
                let Some((w, _)) = self.g.get_key_value(w) else {
                    continue;
                };
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let l = self.low[v].min(self.low[w]);
                    self.low.insert(v, l);
                } else if self.on.contains(w) {
                    let l = self.low[v].min(self.index[w]);
                    self.low.insert(v, l);
                }
            }
            if self.low[v] == self.index[v] {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on.remove(w);
                    comp.push(w.clone());
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    comp.sort();
                    self.out.push(comp);
                }
            }
        }
    }
    let mut t = T {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in g.keys() {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.out
}

/// The checks above would pass on a reader that sees nothing: it must see the imports it is
/// meant to judge.
#[test]
fn the_reader_sees_imports_through_use_trees_super_and_inline_paths() {
    let code = code_of(
        "use crate::world::{geometry::{Circle, Point}, planner};\n\
         pub(crate) use super::x as y;\n\
         fn f() { crate::rng::seeded(1); } // crate::ros::not_this\n\
         #[cfg(test)]\nmod tests { use crate::ros::node; }\n",
    );
    let paths: BTreeSet<String> = paths_in(&code).iter().map(|p| p.join("::")).collect();
    for want in [
        "crate::world::geometry::Circle",
        "crate::world::planner",
        "super::x",
        "crate::rng::seeded",
    ] {
        assert!(paths.contains(want), "{want} not in {paths:?}");
    }
    assert!(!paths.iter().any(|p| p.contains("ros")), "{paths:?}");
    let g = import_graph();
    let agent = vec!["pathfinder".to_string(), "agent".to_string()];
    assert!(
        g[&agent].contains(&vec!["pathfinder".to_string(), "critic".to_string()]),
        "{:?}",
        g[&agent]
    );
    let mut circle = BTreeMap::new();
    let (a, b) = (vec!["a".to_string()], vec!["b".to_string()]);
    circle.insert(a.clone(), BTreeSet::from([b.clone()]));
    circle.insert(b.clone(), BTreeSet::from([a.clone()]));
    assert_eq!(strongly_connected(&circle), vec![vec![a, b]]);
}
