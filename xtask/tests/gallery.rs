//! `cargo xtask reproduce` end to end on a few cheap scenes: outputs, the cache (a second run
//! reuses, `--force` recomputes), failure isolation (a failing and a panicking scene do not
//! stop the others, and the run reports them), and the gallery loaded in a real headless
//! Chromium (every image loads, no error event, a screenshot). Without Chromium the browser part
//! is skipped with a loud message, unless ELASTOCAP_REQUIRE_BROWSER=1 (set by `.ci/run`), where
//! it fails.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::path::{Path, PathBuf};
use xtask::reproduce::{Opts, Outcome, run, run_selected};
use xtask::scenes::Scene;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("xtask-gallery-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn opts(names: &[&str], out: &Path, force: bool) -> Opts {
    Opts {
        names: names.iter().map(|s| s.to_string()).collect(),
        quick: true,
        out: out.to_path_buf(),
        progress: false,
        force,
        jobs: Some(2),
    }
}

#[test]
fn reproduce_caches_and_the_gallery_loads_in_a_browser() {
    let out = tmp("cache");
    let names = ["fig2c", "fig3a", "fig2d"];
    let runs = run(&opts(&names, &out, false), &root()).unwrap();
    assert_eq!(runs.len(), 3);
    for r in &runs {
        assert!(matches!(r.outcome, Outcome::Computed { .. }), "{r:?}");
        assert!(out.join(format!("{}.svg", r.name)).is_file());
        let side: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(format!("{}.json", r.name))).unwrap(),
        )
        .unwrap();
        assert_eq!(side["cache_key"].as_str().map(str::len), Some(16));
    }
    // Same inputs: reused, same files.
    let again = run(&opts(&names, &out, false), &root()).unwrap();
    assert!(
        again
            .iter()
            .all(|r| matches!(r.outcome, Outcome::Reused { .. }))
    );
    // A missing output invalidates that scene only; --force recomputes all.
    std::fs::remove_file(out.join("fig3a.png")).unwrap();
    let third = run(&opts(&names, &out, false), &root()).unwrap();
    for r in &third {
        let computed = matches!(r.outcome, Outcome::Computed { .. });
        assert_eq!(computed, r.name == "fig3a", "{r:?}");
    }
    let forced = run(&opts(&names, &out, true), &root()).unwrap();
    assert!(
        forced
            .iter()
            .all(|r| matches!(r.outcome, Outcome::Computed { .. }))
    );
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    for n in names {
        assert!(
            page.contains(&format!("src=\"{n}.svg\"")),
            "{n} missing from the gallery"
        );
    }
    assert!(page.contains("Fig. 1a"), "schematic panels listed");

    match xtask::browser::find_chromium() {
        Some(_) => {
            let shot = out.join("shot.png");
            let r = xtask::browser::check_gallery(&out.join("index.html"), &shot).unwrap();
            assert!(r.images >= 3, "{r:?}");
            assert!(std::fs::metadata(&shot).unwrap().len() > 10_000);
            // A broken image is caught.
            std::fs::remove_file(out.join("fig2d.svg")).unwrap();
            let err = xtask::browser::check_gallery(&out.join("index.html"), &shot).unwrap_err();
            assert!(format!("{err:#}").contains("fig2d.svg"), "{err:#}");
        }
        None if std::env::var_os("ELASTOCAP_REQUIRE_BROWSER").is_some() => {
            panic!("ELASTOCAP_REQUIRE_BROWSER is set but no Chromium was found")
        }
        None => eprintln!(
            "!!! SKIPPED the browser check: no Chromium on this machine (apt-get install chromium)"
        ),
    }
    std::fs::remove_dir_all(&out).unwrap();
}

fn fails(_: &mut xtask::ctx::Ctx) -> anyhow::Result<()> {
    anyhow::bail!("deliberate failure")
}

fn panics(_: &mut xtask::ctx::Ctx) -> anyhow::Result<()> {
    panic!("deliberate panic")
}

fn draws(ctx: &mut xtask::ctx::Ctx) -> anyhow::Result<()> {
    let p = ctx.path("", "svg");
    std::fs::write(
        &p,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"/>",
    )?;
    ctx.wrote(p);
    Ok(())
}

#[test]
fn a_failing_scene_does_not_stop_the_others() {
    let out = tmp("fail");
    let mk = |name, run| Scene {
        name,
        figure: "test",
        about: "test scene",
        run,
    };
    let scenes = [
        mk("t-fails", fails),
        mk("t-panics", panics),
        mk("t-draws", draws),
    ];
    let refs: Vec<&Scene> = scenes.iter().collect();
    let err = run_selected(&refs, &opts(&[], &out, false), &root()).unwrap_err();
    let msg = format!("{err:#}");
    assert!(
        msg.contains("2 scene(s) failed") && msg.contains("t-fails") && msg.contains("t-panics"),
        "{msg}"
    );
    assert!(out.join("t-draws.svg").is_file());
    assert!(out.join("t-draws.json").is_file());
    assert!(
        !out.join("t-fails.json").exists(),
        "a failed scene leaves no sidecar to reuse"
    );
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(page.contains("deliberate failure") && page.contains("panicked: deliberate panic"));
    std::fs::remove_dir_all(&out).unwrap();
}
