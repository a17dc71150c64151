//! The verification report: one row per claim, written as Markdown.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// What the run is doing now: the task's name, when it started, and when
/// the last line was printed (a claim, a section or a progress line).
struct Status {
    task: String,
    started: Instant,
    printed: Instant,
}

static STATUS: Mutex<Option<Status>> = Mutex::new(None);

/// When the run started (the first progress line), for the progress lines.
static START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();

/// A progress line goes out when nothing was printed for this long.
const QUIET: Duration = Duration::from_secs(8);

/// Print a line on stderr and note the time (the heartbeat stays quiet
/// for [`QUIET`] after it).
pub fn say(line: &str) {
    eprintln!("{line}");
    if let Ok(mut s) = STATUS.lock()
        && let Some(st) = s.as_mut()
    {
        st.printed = Instant::now();
    }
}

/// Name the task now running (printed at once, and again with its elapsed
/// time whenever it runs [`QUIET`] without printing anything).
pub fn progress(task: &str) {
    let now = Instant::now();
    let since = START.get_or_init(Instant::now).elapsed().as_secs_f64();
    eprintln!("   .. [{since:.1} s] {task}");
    if let Ok(mut s) = STATUS.lock() {
        *s = Some(Status {
            task: task.to_string(),
            started: now,
            printed: now,
        });
    }
}

/// Start the heartbeat thread (once per run): a line
/// `.. TASK: still running (N s)` after every [`QUIET`] without output.
pub fn start_heartbeat() {
    std::thread::spawn(|| loop {
        std::thread::sleep(Duration::from_millis(500));
        if let Ok(mut s) = STATUS.lock()
            && let Some(st) = s.as_mut()
            && st.printed.elapsed() >= QUIET
        {
            eprintln!(
                "   .. {}: still running ({:.0} s)",
                st.task,
                st.started.elapsed().as_secs_f64()
            );
            st.printed = Instant::now();
        }
    });
}

/// How far a fair curve's share of a band may miss at length `L` in `d`
/// dimensions: 3 times `2^d x 0.4 / L`, the box error of a low-discrepancy
/// curve (a box is `2^d` anchored boxes; the class A constant 0.4 of
/// docs/MATH.md 2.7), the map's distortion of boxes taken as the factor 3.
pub fn share_limit(length: f64, d: i32) -> f64 {
    3.0 * 2f64.powi(d) * 0.4 / length
}

/// The derivation of [`share_limit`], for the reports.
pub const SHARE_LIMIT_TEXT: &str = "3 x 2^d x 0.4 / L: 2^d anchored boxes of the 0.4/L of docs/MATH.md 2.7, a factor 3 for the map";

/// One checked claim.
#[derive(Clone, Debug)]
pub struct Claim {
    /// Report section (a capability).
    pub section: String,
    /// The claim in words.
    pub claim: String,
    /// Where the paper (or docs/MATH.md) says it.
    pub source: String,
    /// The measured value, formatted.
    pub measured: String,
    /// The threshold, formatted.
    pub threshold: String,
    /// Whether it holds.
    pub pass: bool,
    /// A claim of the paper (else: beyond the paper).
    pub paper: bool,
}

/// A figure in the report.
#[derive(Clone, Debug)]
pub struct FigureRef {
    /// PNG path relative to the report directory.
    pub png: String,
    /// What it shows.
    pub caption: String,
}

/// Claims collected so far.
#[derive(Default)]
pub struct Report {
    /// All claims in order.
    pub claims: Vec<Claim>,
    /// Figures in order.
    pub figures: Vec<FigureRef>,
    /// Free-form Markdown tables `(title, text)`, after the claims.
    pub tables: Vec<(String, String)>,
    /// Seconds per finished section, in order.
    pub timings: Vec<(String, f64)>,
    section: String,
    paper: bool,
    started: Option<Instant>,
}

impl Report {
    /// Register rendered figures (PNG paths, relative to the report
    /// directory as `figures/NAME`), or return the first rendering error.
    pub fn add_figures<'a, I>(&mut self, figs: I) -> Result<(), String>
    where
        I: IntoIterator<Item = (Result<std::path::PathBuf, String>, &'a str)>,
    {
        for (res, caption) in figs {
            let p = res?;
            let name = p
                .file_name()
                .map(|f| f.to_string_lossy())
                .unwrap_or_default();
            self.figures.push(FigureRef {
                png: format!("figures/{name}"),
                caption: caption.to_string(),
            });
        }
        Ok(())
    }

    /// Start a section of the paper's claims.
    pub fn section(&mut self, name: &str) {
        self.start(name, true);
    }

    /// Start a section of claims beyond the paper (the library's own
    /// extensions: other spaces, several coordinates, floors, coverage).
    pub fn section_beyond(&mut self, name: &str) {
        self.start(name, false);
    }

    fn start(&mut self, name: &str, paper: bool) {
        self.paper = paper;
        self.end_section();
        self.started = Some(Instant::now());
        self.section = name.to_string();
        say(&format!("== {name}"));
        progress(name);
    }

    /// Print the running section's time (if one runs) and record it.
    pub fn end_section(&mut self) {
        if let Some(t) = self.started.take() {
            let secs = t.elapsed().as_secs_f64();
            say(&format!("   ({secs:.1} s)"));
            self.timings.push((self.section.clone(), secs));
        }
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
        say(&format!(
            "  [{}] {claim}: {measured} (threshold {threshold})",
            if pass { "pass" } else { "FAIL" }
        ));
        self.claims.push(Claim {
            section: self.section.clone(),
            claim: claim.to_string(),
            source: source.to_string(),
            measured,
            threshold,
            pass,
            paper: self.paper,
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
        for (paper, part) in [(true, "The paper"), (false, "Beyond the paper")] {
            let claims: Vec<&Claim> = self.claims.iter().filter(|c| c.paper == paper).collect();
            if claims.is_empty() {
                continue;
            }
            let f = claims.iter().filter(|c| !c.pass).count();
            let _ = writeln!(
                s,
                "\n# {part} ({} of {} claims pass)\n",
                claims.len() - f,
                claims.len()
            );
            let mut current = String::new();
            for c in claims {
                if c.section != current {
                    current = c.section.clone();
                    let _ = writeln!(s, "\n## {current}\n");
                    let _ = writeln!(s, "| claim | source | measured | threshold | result |");
                    let _ = writeln!(s, "|---|---|---|---|---|");
                }
                // A bare `|` inside a cell would end it.
                let cell = |t: &str| t.replace('|', "\\|");
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} |",
                    cell(&c.claim),
                    cell(&c.source),
                    cell(&c.measured),
                    cell(&c.threshold),
                    if c.pass { "pass" } else { "**FAIL**" }
                );
            }
        }
        for (title, text) in &self.tables {
            let _ = writeln!(s, "\n## {title}\n\n{text}");
        }
        if !self.figures.is_empty() {
            let _ = writeln!(s, "\n## Figures\n");
            for f in &self.figures {
                let _ = writeln!(s, "**{}**\n\n![{}]({})\n", f.caption, f.caption, f.png);
            }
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

    /// HTML text of the report, with the PNGs embedded (data URIs), so the
    /// file stands alone.
    pub fn html(&self, dir: &Path, title: &str, notes: &[String]) -> String {
        let esc = |t: &str| {
            t.replace('&', "&amp;")
                .replace('<', "&lt;")
                .replace('>', "&gt;")
        };
        let mut s = String::new();
        let _ = writeln!(
            s,
            "<!doctype html><html><head><meta charset=\"utf-8\"><title>{0}</title><style>\
             body{{font-family:sans-serif;max-width:1250px;margin:2em auto;}}\
             table{{border-collapse:collapse;width:100%;margin-bottom:1em}}\
             td,th{{border:1px solid #ccc;padding:4px 6px;font-size:13px;vertical-align:top}}\
             th{{background:#f0f0f0}} .pass{{color:#1a7f37;font-weight:bold}} .fail{{color:#c00;font-weight:bold}}\
             img{{max-width:100%;border:1px solid #ddd}}</style></head><body><h1>{0}</h1>",
            esc(title)
        );
        for n in notes {
            let _ = writeln!(s, "<p>{}</p>", esc(n));
        }
        for (paper, part) in [(true, "The paper"), (false, "Beyond the paper")] {
            let claims: Vec<&Claim> = self.claims.iter().filter(|c| c.paper == paper).collect();
            if claims.is_empty() {
                continue;
            }
            let _ = writeln!(s, "<h1>{part}</h1>");
            let mut current = String::new();
            for c in claims {
                if c.section != current {
                    if !current.is_empty() {
                        let _ = writeln!(s, "</table>");
                    }
                    current = c.section.clone();
                    let _ = writeln!(
                        s,
                        "<h2>{}</h2><table><tr><th>claim</th><th>source</th><th>measured</th><th>threshold</th><th>result</th></tr>",
                        esc(&current)
                    );
                }
                let _ = writeln!(
                    s,
                    "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td></tr>",
                    esc(&c.claim),
                    esc(&c.source),
                    esc(&c.measured),
                    esc(&c.threshold),
                    if c.pass { "pass" } else { "fail" },
                    if c.pass { "pass" } else { "FAIL" }
                );
            }
            if !current.is_empty() {
                let _ = writeln!(s, "</table>");
            }
        }
        let n = self.claims.len();
        let f = self.failures();
        let _ = writeln!(
            s,
            "<h2>Summary: {} of {n} claims pass{}</h2>",
            n - f,
            if f > 0 {
                format!(", {f} FAIL")
            } else {
                String::new()
            }
        );
        for (title, text) in &self.tables {
            let _ = writeln!(s, "<h2>{}</h2><pre>{}</pre>", esc(title), esc(text));
        }
        if !self.figures.is_empty() {
            let _ = writeln!(s, "<h2>Figures</h2>");
            for fig in &self.figures {
                let data = std::fs::read(dir.join(&fig.png)).unwrap_or_default();
                let _ = writeln!(
                    s,
                    "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption></figure>",
                    esc(&fig.caption),
                    base64(&data)
                );
            }
        }
        let _ = writeln!(s, "</body></html>");
        s
    }

    /// Write `report.md` and `report.html` into `dir`.
    pub fn write(&self, dir: &Path, title: &str, notes: &[String]) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        std::fs::write(dir.join("report.md"), self.markdown(title, notes))?;
        std::fs::write(dir.join("report.html"), self.html(dir, title, notes))
    }
}

/// Standard base64 (RFC 4648) of `data`.
pub fn base64(data: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut o = String::with_capacity(data.len().div_ceil(3) * 4);
    for c in data.chunks(3) {
        let b = [c[0], *c.get(1).unwrap_or(&0), *c.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        o.push(T[(n >> 18) as usize & 63] as char);
        o.push(T[(n >> 12) as usize & 63] as char);
        o.push(if c.len() > 1 {
            T[(n >> 6) as usize & 63] as char
        } else {
            '='
        });
        o.push(if c.len() > 2 {
            T[n as usize & 63] as char
        } else {
            '='
        });
    }
    o
}
