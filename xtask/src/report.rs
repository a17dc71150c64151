//! The verification report: one row per claim, written as Markdown.

use std::fmt::Write as _;
use std::path::Path;

/// One checked claim.
#[derive(Clone, Debug)]
pub struct Claim {
    /// Report section (a capability).
    pub section: String,
    /// The claim in words.
    pub claim: String,
    /// Where the paper (or MATH.md) says it.
    pub source: String,
    /// The measured value, formatted.
    pub measured: String,
    /// The threshold, formatted.
    pub threshold: String,
    /// Whether it holds.
    pub pass: bool,
}

/// Claims collected so far.
#[derive(Default)]
pub struct Report {
    /// All claims in order.
    pub claims: Vec<Claim>,
    section: String,
}

impl Report {
    /// Start a section.
    pub fn section(&mut self, name: &str) {
        self.section = name.to_string();
        eprintln!("== {name}");
    }

    /// Record a claim and print it.
    pub fn claim(
        &mut self,
        claim: &str,
        source: &str,
        measured: String,
        threshold: String,
        pass: bool,
    ) {
        eprintln!(
            "  [{}] {claim}: {measured} (threshold {threshold})",
            if pass { "pass" } else { "FAIL" }
        );
        self.claims.push(Claim {
            section: self.section.clone(),
            claim: claim.to_string(),
            source: source.to_string(),
            measured,
            threshold,
            pass,
        });
    }

    /// Number of failed claims.
    pub fn failures(&self) -> usize {
        self.claims.iter().filter(|c| !c.pass).count()
    }

    /// Markdown text of the report.
    pub fn markdown(&self, title: &str, notes: &[String]) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# {title}\n");
        for n in notes {
            let _ = writeln!(s, "{n}\n");
        }
        let mut current = String::new();
        for c in &self.claims {
            if c.section != current {
                current = c.section.clone();
                let _ = writeln!(s, "\n## {current}\n");
                let _ = writeln!(s, "| claim | source | measured | threshold | result |");
                let _ = writeln!(s, "|---|---|---|---|---|");
            }
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                c.claim,
                c.source,
                c.measured,
                c.threshold,
                if c.pass { "pass" } else { "**FAIL**" }
            );
        }
        let n = self.claims.len();
        let f = self.failures();
        let _ = writeln!(
            s,
            "\n**Summary: {} of {n} claims pass{}.**",
            n - f,
            if f > 0 {
                format!(", {f} FAIL")
            } else {
                String::new()
            }
        );
        s
    }

    /// Write `report.md` into `dir`.
    pub fn write(&self, dir: &Path, title: &str, notes: &[String]) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        std::fs::write(dir.join("report.md"), self.markdown(title, notes))
    }
}
