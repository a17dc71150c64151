//! The repository explains itself: every Markdown file named in a source or
//! doc file exists in the repository, every citation of a docs/MATH.md
//! section names a section the file has, Markdown links and anchors
//! resolve, nothing points outside the repository, and no tracker tags.
//!
//! The checker walks the files itself (no git needed); [`checker_finds_planted_problems`]
//! runs it on a small planted tree to show that it can fail.

use std::path::{Path, PathBuf};

/// Files written by the tools rather than committed (`cargo xtask verify`
/// writes its report into `target/verify`).
const GENERATED: &[&str] = &["report.md"];

/// Directories that are not part of the sources (build output, git, and
/// the virtual environments of the Python build, ignored by git).
const SKIP_DIRS: &[&str] = &["target", ".git", "venv", ".venv"];

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the ldc-tests crate lives one level below the repository root")
        .to_path_buf()
}

/// Every text file under `root`, outside [`SKIP_DIRS`].
fn text_files(root: &Path) -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut entries: Vec<_> = entries.filter_map(Result::ok).collect();
        entries.sort_by_key(|e| e.file_name());
        for e in entries {
            let path = e.path();
            let name = e.file_name();
            if SKIP_DIRS.iter().any(|s| name == *s) {
                continue;
            }
            if path.is_dir() {
                stack.push(path);
            } else if let Ok(text) = std::fs::read_to_string(&path) {
                out.push((path, text));
            }
        }
    }
    out
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/')
}

/// The `*.md` names mentioned in `text`, with their 1-based line.
fn md_mentions(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        let mut from = 0;
        while let Some(pos) = line[from..].find(".md") {
            let end = from + pos + 3;
            from = end;
            if line[end..]
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphanumeric() || c == '_')
            {
                continue; // `.mdx`, `.md_file`, ...
            }
            let start = line[..end - 3]
                .char_indices()
                .rev()
                .take_while(|&(_, c)| is_path_char(c))
                .last()
                .map_or(end - 3, |(i, _)| i);
            let name = &line[start..end];
            let url = line[..start].ends_with(':') || name.starts_with("//");
            if start == end - 3 || url {
                continue;
            }
            out.push((ln + 1, name.trim_start_matches("./").to_string()));
        }
    }
    out
}

/// Section numbers of docs/MATH.md: `## 2. Discrepancy` gives `2`,
/// `### 2.4 Curves` gives `2.4`.
fn math_sections(text: &str) -> Vec<String> {
    text.lines()
        .filter(|l| l.starts_with('#'))
        .filter_map(|l| {
            let t = l.trim_start_matches('#').trim_start();
            let num: String = t
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let num = num.trim_end_matches('.');
            (!num.is_empty()).then(|| num.to_string())
        })
        .collect()
}

/// The section numbers cited after each "docs/MATH.md section(s)" in `line`.
fn cited_sections(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    for key in [
        concat!("MATH", ".md sections "),
        concat!("MATH", ".md section "),
    ] {
        let mut from = 0;
        while let Some(pos) = line[from..].find(key) {
            let rest = &line[from + pos + key.len()..];
            from += pos + key.len();
            let list: String = rest
                .chars()
                .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | ',' | '-' | ' '))
                .collect();
            for n in list.split([',', '-', ' ']) {
                let n = n.trim_end_matches('.');
                if !n.is_empty() {
                    out.push(n.to_string());
                }
            }
        }
    }
    out
}

/// GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// Problems with the Markdown links `[text](target)` of one Markdown file.
fn link_problems(path: &Path, rel: &str, text: &str) -> Vec<String> {
    let mut anchors: Vec<String> = text
        .lines()
        .filter(|l| l.starts_with('#'))
        .map(|l| slug(l.trim_start_matches('#')))
        .collect();
    let mut rest = text;
    while let Some(pos) = rest.find("id=\"") {
        rest = &rest[pos + 4..];
        if let Some(end) = rest.find('"') {
            anchors.push(rest[..end].to_string());
        }
    }
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut out = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        let mut from = 0;
        while let Some(pos) = line[from..].find("](") {
            let start = from + pos + 2;
            let Some(len) = line[start..].find(')') else {
                break;
            };
            let target = &line[start..start + len];
            from = start + len;
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            if let Some(anchor) = target.strip_prefix('#') {
                if !anchors.iter().any(|a| a == anchor) {
                    out.push(format!(
                        "{rel}:{}: link to missing anchor #{anchor}",
                        ln + 1
                    ));
                }
            } else {
                let file = target.split('#').next().unwrap_or(target);
                if !file.is_empty() && !dir.join(file).exists() {
                    out.push(format!("{rel}:{}: link to missing file {file}", ln + 1));
                }
            }
        }
    }
    out
}

/// The word "issue" followed by a number (with or without `#`): a reference
/// to a tracker the repository does not contain.
fn has_tracker_tag(line: &str) -> bool {
    let lower = line.to_lowercase();
    let mut from = 0;
    while let Some(pos) = lower[from..].find("issue") {
        let after = lower[from + pos + 5..].trim_start_matches([' ', '#']);
        let spaced = lower[from + pos + 5..].starts_with([' ', '#']);
        if spaced && after.starts_with(|c: char| c.is_ascii_digit()) {
            return true;
        }
        from += pos + 5;
    }
    false
}

/// Every problem found under `root`, one line each.
fn check(root: &Path) -> Vec<String> {
    let outside = [["..", "/shared"].concat(), ["/work", "/shared"].concat()];
    let math = std::fs::read_to_string(root.join("docs/MATH.md")).unwrap_or_default();
    let sections = math_sections(&math);
    let mut problems = Vec::new();
    for (path, text) in text_files(root) {
        let rel = path
            .strip_prefix(root)
            .unwrap_or(&path)
            .display()
            .to_string();
        let dir = path.parent().unwrap_or(root);
        for (ln, name) in md_mentions(&text) {
            let base = name.rsplit('/').next().unwrap_or(&name);
            if name.starts_with("target/") || GENERATED.contains(&base) {
                continue;
            }
            if !root.join(&name).exists() && !dir.join(&name).exists() {
                problems.push(format!(
                    "{rel}:{ln}: names {name}, which is not in the repository"
                ));
            }
        }
        for (i, line) in text.lines().enumerate() {
            for s in cited_sections(line) {
                if !sections.contains(&s) {
                    problems.push(format!(
                        "{rel}:{}: cites docs/MATH.md section {s}, which does not exist",
                        i + 1
                    ));
                }
            }
            for o in &outside {
                if line.contains(o.as_str()) {
                    problems.push(format!(
                        "{rel}:{}: points outside the repository ({o})",
                        i + 1
                    ));
                }
            }
            if has_tracker_tag(line) {
                problems.push(format!("{rel}:{}: tracker tag: {}", i + 1, line.trim()));
            }
        }
        if rel.ends_with(".md") {
            problems.extend(link_problems(&path, &rel, &text));
        }
    }
    problems
}

#[test]
fn repository_references_resolve() {
    let root = repo_root();
    assert!(
        root.join("docs/MATH.md").is_file(),
        "docs/MATH.md is missing"
    );
    let problems = check(&root);
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn math_md_has_sections_one_to_nine() {
    let math = std::fs::read_to_string(repo_root().join("docs/MATH.md")).unwrap();
    let s = math_sections(&math);
    for n in 1..=9 {
        assert!(s.contains(&n.to_string()), "section {n} missing: {s:?}");
    }
    for sub in ["7.1", "7.2", "7.3"] {
        assert!(s.contains(&sub.to_string()), "section {sub} missing");
    }
}

/// The checker on a planted tree: each kind of bad reference is reported,
/// the good ones are not.
#[test]
fn checker_finds_planted_problems() {
    let root = std::env::temp_dir().join(format!("ldc-docs-refs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.join("docs")).unwrap();
    std::fs::create_dir_all(root.join("src")).unwrap();
    let math =
        "# T\n\n<a id=\"s1\"></a>\n## 1. One\n\n### 1.2 Sub\n\n[to one](#s1) [to sub](#12-sub)\n";
    let bad_md = format!("[gone](#{}) [file](missing.{})\n", "nowhere", "png");
    let bad = concat!("docs/bad", ".md");
    let files = [
        ("docs/MATH.md", math.to_string()),
        (bad, bad_md),
        (
            "src/good.rs",
            format!(
                "// docs/MATH.md section 1.2, docs/{}.md sections 1, 1.2; target/verify/{}.md\n",
                "MATH", "report"
            ),
        ),
        ("src/missing.rs", format!("// see docs/{}.md\n", "NOPE")),
        ("src/section.rs", format!("// docs/MATH.md section {}\n", 3)),
        (
            "src/outside.rs",
            format!("// {}/notes.txt\n", ["..", "/shared"].concat()),
        ),
        ("src/tag.rs", format!("// the goal of {} {}\n", "issue", 7)),
    ];
    for (name, text) in &files {
        std::fs::write(root.join(name), text).unwrap();
    }
    let problems = check(&root);
    let _ = std::fs::remove_dir_all(&root);
    let has = |file: &str, what: &str| {
        problems
            .iter()
            .any(|p| p.starts_with(file) && p.contains(what))
    };
    assert!(has("src/missing.rs", "names docs/NOPE"), "{problems:?}");
    assert!(has("src/section.rs", "section 3"), "{problems:?}");
    assert!(has("src/outside.rs", "outside"), "{problems:?}");
    assert!(has("src/tag.rs", "tracker tag"), "{problems:?}");
    assert!(has(bad, "anchor #nowhere"), "{problems:?}");
    assert!(has(bad, "missing file missing.png"), "{problems:?}");
    assert!(
        !problems
            .iter()
            .any(|p| p.starts_with("src/good.rs") || p.starts_with("docs/MATH.md")),
        "{problems:?}"
    );
    assert_eq!(problems.len(), 6, "{problems:?}");
}
