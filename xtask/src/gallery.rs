//! The gallery `<out>/index.html` that `cargo xtask reproduce` writes: every figure (SVG) beside
//! a caption in our words, the paper's numbers beside ours (from `tests/data/claims.json` and
//! the regression file), run time and the commit that made it, and the schematic panels that
//! are not reproduced. A small script on the page records, in `<body data-…>` attributes, how
//! many images loaded and every error event, for the headless-browser test.

use crate::outcome::{Outcome, SceneRun};
use crate::scenes;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Our words for what each figure shows (the paper's caption, paraphrased) — keyed by scene.
pub fn caption(scene: &str) -> &'static str {
    match scene {
        "special-functions" => {
            "The spherical Bessel functions j_l that the sphere's dispersion relation is built \
             from: on the real axis, along complex rays and over the complex plane, with the \
             relative error of our implementation against 40-digit mpmath."
        }
        "fig2b" => {
            "Stability of an active elastocapillary sphere: the surface tension |γ̃_R| = |γ|/(μR) \
             at which the sphere first goes unstable, against the bending modulus κ̃_R = κ/(μR³). \
             Colours give the unstable mode number l, selected by the competition of shear and \
             bending; insets show the l = 2, 3, 4 shapes."
        }
        "fig2c" => {
            "Dispersion ω̃_R of the sphere's oscillations at the three marked points of Fig. 2b: a \
             single mode turns unstable (Im ω̃_R > 0, dashed) as the threshold is crossed."
        }
        "fig2d" => {
            "The half-space limit R → ∞: each value of κ̃_γ = κμ²/|γ|³ gives a curve |γ̃_R| ∝ \
             κ̃_R^{1/3} that the sphere's threshold approaches for small κ̃_R."
        }
        "fig2e" => {
            "The half-space phase diagram collapses to one dimension: below κ̃*_γ = 1/27 the flat \
             surface is unstable at q̃_γ = 3; above it a region of negative group velocity of \
             surface waves remains, a vestige of the activity."
        }
        "fig2f" => {
            "Surface-wave dispersion of the half-space for several κ̃_γ: first a range of negative \
             group velocity, then instability (Im ω̃_γ > 0) as κ̃_γ decreases."
        }
        "fig3a" => {
            "Large deformations as homogeneous ellipsoids of stretch λ: prolate worms for λ > 1, \
             oblate pancakes for λ < 1."
        }
        "fig3b" => {
            "Worm/pancake phase diagram of the Mooney–Rivlin theory at κ̃_R = 0.3 in material \
             nonlinearity α̃ and activity |γ̃_R|: three first-order lines (sphere–worm, \
             sphere–pancake, the worm-to-pancake snap-through) meet at a critical point."
        }
        "fig3c" => {
            "The effective energy F̃(λ) along cuts across the three transition lines of Fig. 3b: \
             two minima exchange stability at each line."
        }
        "fig3f" => {
            "An initially anisotropic body (stretch λ₀) splits the critical point; a cut in \
             |γ̃_R| × λ₀ through it is the Ising-like transition of the Landau theory."
        }
        "figS-varying-kappa" => {
            "The transition lines and the critical point move with κ̃_R: larger bending drives the \
             critical point to larger activity and smaller nonlinearity, widening the worm region."
        }
        "figS-gent" => {
            "The Gent model: cuts of the phase diagram in κ̃_R × |γ̃_R| at β = 0 and β > 0 (the \
             critical point does not move), and in β × |γ̃_R| above and below κ̃*_R."
        }
        "fig1f" => {
            "Feature sharpening: a cone of slope θ under negative surface tension deforms into a \
             cusp |Z(R)| ∝ θ⁻¹ R^{1/4} near its tip."
        }
        "fig3d" => {
            "Relaxed ball-and-spring meshes at the paper's parameters: the near-sphere before the \
             fold, the elongated shape after the snap-through, and the shapes on either side of \
             the second snap."
        }
        "fig3e" => {
            "Theory against simulation: the fitted stretch λ of the meshed ball against |γ̃_R| for \
             α_m = 0, 0.3, 0.4, with λ_m mapped to γ both by the paper's Eq. lambdamtogamma and \
             by the surface stress of the network, and the Mooney–Rivlin minima overlaid."
        }
        "conventions" => {
            "Choices the paper leaves open in its microscopic model (per-spring constant, surface \
             stiffness, surface model, bending reference): onset, fold, final shape and mesh \
             health of the α_m = 0 and 0.4 sweeps under each."
        }
        "universality" => {
            "Universality, simulated: a cube of the ball's volume against the ball, both meshed \
             at the paper's edge, swept in λ_m at several α_m to their first transition: where \
             each goes, how far, and into which shape (rest-angle bending reference)."
        }
        "cone-sharpening" => {
            "Feature sharpening, simulated: a cone of the authors' proportions, base pinned, under \
             increasing activity with and without bending: its profile against the slice-by-slice \
             cylinder model with the network's own μ and surface stress, and Z against R beside \
             the 1/4 of Eq. cusp."
        }
        "continuum-limit" => {
            "Towards the continuum: the α_m = 0.4 sweep of the ball at several mesh spacings \
             (three seeds each) with k_m ∝ a³, B_m ∝ a⁻³ (μ fixed), the transition extrapolated to a → 0 \
             beside the continuum theory's l = 2 threshold and critical point at the measured μ."
        }
        "spectrum" => {
            "Beyond the paper: the lowest eigenvalues of the Hessian of the relaxed ball-spring \
             ball (rigid motions removed) along the α_m = 0.4 sweep, each mode coloured by the \
             polar number l of its surface displacement, against |γ̃_R|; dashed: where the static \
             limit of Eq. DispersionSphere puts the l = 2 instability with the measured μ and \
             several bending moduli κ; solid: the fold of the sweep."
        }
        "figS-mesh" => {
            "Cut-through of the meshed ball used in the simulations (R = 1, a = 0.2): \
             pre-stressed surface springs blue, bulk springs orange; dihedral-angle and \
             edge-length histograms."
        }
        _ => "",
    }
}

/// A claim of the paper tied to a scene, with our value when a regression checks it.
struct KeyNumber {
    claim: String,
    paper: String,
    ours: Option<String>,
    status: String,
}

fn key_numbers(root: &Path) -> Vec<(String, KeyNumber)> {
    let read = |p: PathBuf| -> Option<serde_json::Value> {
        serde_json::from_str(&std::fs::read_to_string(p).ok()?).ok()
    };
    let Some(claims) = read(root.join("tests/data/claims.json")) else {
        return Vec::new();
    };
    let regs = read(root.join("tests/data/regression.json")).unwrap_or_default();
    let reg_value = |id: &str| -> Option<String> {
        let r = regs
            .as_array()?
            .iter()
            .find(|r| r["id"].as_str() == Some(id))?;
        let v = r["value"].as_f64()?;
        let tol = r["abs_tol"]
            .as_f64()
            .unwrap_or(0.0)
            .max(r["rel_tol"].as_f64().unwrap_or(0.0) * v.abs());
        Some(if tol > 0.0 {
            format!("{} ± {}", fmt_num(v), fmt_num(tol))
        } else {
            fmt_num(v)
        })
    };
    let mut out = Vec::new();
    for c in claims.as_array().into_iter().flatten() {
        let Some(scene) = c["scene"].as_str() else {
            continue;
        };
        let s = |k: &str| c[k].as_str().unwrap_or("").to_string();
        let ours = c["regression"]
            .as_str()
            .and_then(reg_value)
            .or_else(|| c["ours"].as_str().map(str::to_string));
        out.push((
            scene.to_string(),
            KeyNumber {
                claim: s("claim"),
                paper: s("paper"),
                ours,
                status: s("status"),
            },
        ));
    }
    out
}

fn fmt_num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&v.abs()) {
        let s = format!("{v:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{v:.4e}")
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// UTC date and time now, `YYYY-MM-DD HH:MM`.
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rem / 3600,
        rem % 3600 / 60
    )
}

const STYLE: &str = "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1180px;\
margin:2em auto;padding:0 1em;color:#222;line-height:1.4}h1{font-size:1.6em}h2{font-size:1.25em;\
margin-top:2.2em;border-bottom:1px solid #ccc}figure{margin:1em 0}figure img{max-width:100%;\
height:auto;border:1px solid #eee}table{border-collapse:collapse;margin:0.6em 0;font-size:0.92em}\
td,th{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left;vertical-align:top}\
.meta{color:#555;font-size:0.9em}.failed{color:#b00020;font-weight:bold}.reused{color:#555}\
nav a{margin-right:0.7em;white-space:nowrap}";

/// The check the headless-browser test reads back: images loaded, broken, and error events.
const CHECK_SCRIPT: &str = "<script>\n\
var errors=[];\n\
window.addEventListener('error',function(e){var t=e.target;errors.push(t&&t.src?('load: '+t.src):('js: '+e.message));},true);\n\
window.addEventListener('load',function(){var imgs=Array.prototype.slice.call(document.images);\n\
var broken=imgs.filter(function(i){return !(i.complete&&i.naturalWidth>0&&i.naturalHeight>0);});\n\
document.body.setAttribute('data-images',String(imgs.length));\n\
document.body.setAttribute('data-broken',broken.map(function(i){return i.getAttribute('src');}).join(' '));\n\
document.body.setAttribute('data-errors',errors.join(' | '));\n\
document.body.setAttribute('data-checked','yes');});\n\
</script>\n";

/// Writes `<out>/index.html`; returns its path.
pub fn write(out: &Path, root: &Path, runs: &[SceneRun], quick: bool) -> anyhow::Result<PathBuf> {
    let (commit, dirty) = crate::ctx::git_state();
    let numbers = key_numbers(root);
    let mut h = String::new();
    writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n\
         <title>elastocap: the paper's figures, reproduced</title>\n<style>{STYLE}</style>\n\
         {CHECK_SCRIPT}</head><body>"
    )?;
    writeln!(
        h,
        "<h1>Active elastocapillarity: the paper's figures, reproduced</h1>"
    )?;
    let count = |f: fn(&Outcome) -> bool| runs.iter().filter(|r| f(&r.outcome)).count();
    writeln!(
        h,
        "<p class=\"meta\">Made by <code>cargo xtask reproduce{}</code> on {} at commit {}{}: {} \
         scenes, {} computed, {} reused from the cache, {} failed. Numbers marked ± are checked \
         by <code>cargo xtask regress</code> within that tolerance; the claims table is \
         <code>docs/results.md</code>.</p>",
        if quick { " --quick" } else { "" },
        utc_now(),
        esc(commit.as_deref().unwrap_or("unknown")),
        if dirty == Some(true) {
            " (uncommitted changes)"
        } else {
            ""
        },
        runs.len(),
        count(|o| matches!(o, Outcome::Computed { .. })),
        count(|o| matches!(o, Outcome::Reused { .. })),
        count(|o| matches!(o, Outcome::Failed { .. })),
    )?;
    write!(h, "<nav>")?;
    for r in runs {
        write!(h, "<a href=\"#{}\">{}</a> ", esc(r.name), esc(r.figure))?;
    }
    writeln!(h, "<a href=\"#schematic\">not reproduced</a></nav>")?;
    for r in runs {
        writeln!(
            h,
            "<h2 id=\"{}\">{} <span class=\"meta\">({})</span></h2>",
            esc(r.name),
            esc(r.figure),
            esc(r.name)
        )?;
        writeln!(h, "<p>{}</p>", esc(caption(r.name)))?;
        match &r.outcome {
            Outcome::Computed { seconds } => writeln!(
                h,
                "<p class=\"meta\">Computed in {seconds:.1} s at commit {}.</p>",
                esc(short(commit.as_deref()))
            )?,
            Outcome::Reused { seconds, commit } => writeln!(
                h,
                "<p class=\"meta reused\">Reused: computed in {seconds:.1} s at commit {}; its \
                 inputs have not changed since.</p>",
                esc(short(commit.as_deref()))
            )?,
            Outcome::Failed { error } => writeln!(
                h,
                "<p class=\"failed\">This scene failed: {}</p>",
                esc(error)
            )?,
        }
        let mut pictures: Vec<&PathBuf> = r
            .files
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "svg"))
            .collect();
        if pictures.is_empty() {
            pictures = r
                .files
                .iter()
                .filter(|p| p.extension().is_some_and(|e| e == "png"))
                .collect();
        }
        // The main picture (`<scene>.svg`) first, then the others by name.
        let main = format!("{}.", r.name);
        pictures.sort_by_key(|p| {
            let f = p
                .file_name()
                .map_or(String::new(), |f| f.to_string_lossy().into_owned());
            (!f.starts_with(&main), f)
        });
        for p in pictures {
            let name = p
                .file_name()
                .map_or(String::new(), |f| f.to_string_lossy().into_owned());
            writeln!(
                h,
                "<figure><img src=\"{0}\" alt=\"{1}: {0}\" loading=\"eager\"></figure>",
                esc(&name),
                esc(r.figure)
            )?;
        }
        let mine: Vec<&KeyNumber> = numbers
            .iter()
            .filter(|(s, _)| s == r.name)
            .map(|(_, k)| k)
            .collect();
        if !mine.is_empty() {
            writeln!(
                h,
                "<table><tr><th>claim</th><th>paper</th><th>ours</th><th>status</th></tr>"
            )?;
            for k in mine {
                writeln!(
                    h,
                    "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                    esc(&k.claim),
                    esc(&k.paper),
                    esc(k.ours.as_deref().unwrap_or("—")),
                    esc(&k.status)
                )?;
            }
            writeln!(h, "</table>")?;
        }
    }
    writeln!(
        h,
        "<h2 id=\"schematic\">Panels not reproduced</h2>\n<table><tr><th>panel</th><th>why</th></tr>"
    )?;
    for (panel, why) in scenes::SCHEMATIC {
        writeln!(h, "<tr><td>{}</td><td>{}</td></tr>", esc(panel), esc(why))?;
    }
    writeln!(h, "</table>\n</body></html>")?;
    let path = out.join("index.html");
    let tmp = out.join(".index.html.tmp");
    std::fs::write(&tmp, h)?;
    std::fs::rename(&tmp, &path)?;
    Ok(path)
}

/// A commit's first ten hex digits ("unknown" without one).
pub(crate) fn short(c: Option<&str>) -> &str {
    c.map_or("unknown", |c| &c[..c.len().min(10)])
}
