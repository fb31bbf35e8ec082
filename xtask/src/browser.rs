//! The gallery test in a real browser: headless Chromium (Debian's `chromium` package) loads
//! `index.html`, the page's own script records how many images loaded and every error event
//! in `<body data-…>` attributes, and `--dump-dom` hands the page back after the load event.
//! A second run saves a screenshot.

use anyhow::{Context, bail};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The browser binary: `$CHROMIUM` if set, else the first of chromium, chromium-browser,
/// google-chrome, google-chrome-stable on the PATH.
pub fn find_chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for name in [
        "chromium",
        "chromium-browser",
        "google-chrome",
        "google-chrome-stable",
    ] {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// What the page reported.
#[derive(Debug, Clone)]
pub struct Report {
    /// Images on the page (all loaded with a non-zero size, or the check failed).
    pub images: usize,
}

/// Runs the browser with `args` and a private profile; its stdout and stderr, or an error after
/// `limit`.
fn run_browser(bin: &Path, args: &[String], limit: Duration) -> anyhow::Result<(String, String)> {
    let profile = std::env::temp_dir().join(format!("xtask-chromium-{}", std::process::id()));
    std::fs::create_dir_all(&profile)?;
    let out_path = profile.join("stdout.txt");
    let err_path = profile.join("stderr.txt");
    let mut child = Command::new(bin)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--enable-logging=stderr",
            "--v=0",
            "--allow-file-access-from-files",
        ])
        .arg(format!(
            "--user-data-dir={}",
            profile.join("profile").display()
        ))
        .args(args)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path)?)
        .stderr(std::fs::File::create(&err_path)?)
        .spawn()
        .with_context(|| format!("cannot start {}", bin.display()))?;
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait()? {
            let out = std::fs::read_to_string(&out_path).unwrap_or_default();
            let err = std::fs::read_to_string(&err_path).unwrap_or_default();
            let _ = std::fs::remove_dir_all(&profile);
            if !status.success() {
                bail!("{} exited with {status}: {}", bin.display(), tail(&err));
            }
            return Ok((out, err));
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            let _ = std::fs::remove_dir_all(&profile);
            bail!("{} did not finish within {limit:?}", bin.display());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn tail(s: &str) -> String {
    let lines: Vec<&str> = s.lines().collect();
    lines[lines.len().saturating_sub(8)..].join("\n")
}

/// The value of `name="…"` on the `<body>` tag of a serialised DOM.
fn body_attr(dom: &str, name: &str) -> Option<String> {
    let body = &dom[dom.find("<body")?..];
    let body = &body[..body.find('>')?];
    let key = format!("{name}=\"");
    let start = body.find(&key)? + key.len();
    let end = body[start..].find('"')? + start;
    Some(
        body[start..end]
            .replace("&quot;", "\"")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&amp;", "&"),
    )
}

/// Loads `index` in headless Chromium and checks it: the page's check ran, it has at least one
/// image, none is broken, no error event fired and the browser logged no console message; then
/// saves a 1280-pixel-wide screenshot to `screenshot`.
pub fn check_gallery(index: &Path, screenshot: &Path) -> anyhow::Result<Report> {
    let bin = find_chromium().context(
        "no Chromium found (install Debian's `chromium` package, or set CHROMIUM to the binary)",
    )?;
    let index = std::fs::canonicalize(index)
        .with_context(|| format!("no gallery at {}", index.display()))?;
    let url = format!("file://{}", index.display());
    let limit = Duration::from_secs(120);
    let (dom, log) = run_browser(
        &bin,
        &[
            "--virtual-time-budget=15000".into(),
            "--dump-dom".into(),
            url.clone(),
        ],
        limit,
    )?;
    if body_attr(&dom, "data-checked").as_deref() != Some("yes") {
        bail!(
            "the page's check did not run (no data-checked on <body>); browser log: {}",
            tail(&log)
        );
    }
    let images: usize = body_attr(&dom, "data-images")
        .and_then(|v| v.parse().ok())
        .context("no data-images on <body>")?;
    let broken = body_attr(&dom, "data-broken").unwrap_or_default();
    let errors = body_attr(&dom, "data-errors").unwrap_or_default();
    let console: Vec<&str> = log.lines().filter(|l| l.contains("CONSOLE")).collect();
    if images == 0 {
        bail!("the gallery has no images");
    }
    if !broken.trim().is_empty() {
        bail!("images that did not load (or have zero size): {broken}");
    }
    if !errors.trim().is_empty() {
        bail!("error events on the page: {errors}");
    }
    if !console.is_empty() {
        bail!("console messages: {}", console.join("\n"));
    }
    if let Some(dir) = screenshot.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let shot = std::path::absolute(screenshot)?;
    let _ = std::fs::remove_file(&shot);
    run_browser(
        &bin,
        &[
            "--hide-scrollbars".into(),
            "--window-size=1280,2400".into(),
            "--virtual-time-budget=15000".into(),
            format!("--screenshot={}", shot.display()),
            url,
        ],
        limit,
    )?;
    let size = std::fs::metadata(&shot).map(|m| m.len()).unwrap_or(0);
    if size == 0 {
        bail!("the browser wrote no screenshot to {}", shot.display());
    }
    Ok(Report { images })
}

#[cfg(test)]
mod tests {
    use super::body_attr;

    #[test]
    fn body_attributes_are_read_back() {
        let dom = "<html><head></head><body data-images=\"3\" data-broken=\"\" \
                   data-errors=\"load: a &amp; b\" data-checked=\"yes\"><p>x</p></body></html>";
        assert_eq!(body_attr(dom, "data-images").as_deref(), Some("3"));
        assert_eq!(body_attr(dom, "data-broken").as_deref(), Some(""));
        assert_eq!(
            body_attr(dom, "data-errors").as_deref(),
            Some("load: a & b")
        );
        assert_eq!(body_attr(dom, "data-missing"), None);
        assert_eq!(body_attr("<html>", "data-images"), None);
    }
}
