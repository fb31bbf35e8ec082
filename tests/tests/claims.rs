//! The claims table: every entry of `tests/data/claims.json` is valid, and the committed
//! `docs/results.md` is what `cargo xtask claims` renders from it and the regression file.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use elastocap_tests::{claims, regression};

#[test]
fn every_claim_is_valid() {
    let all = claims::load().expect("claims.json readable");
    let entries = regression::load().expect("regression.json readable");
    assert!(!all.is_empty(), "claims.json holds no claims");
    let problems = claims::validate(&all, &entries);
    assert!(
        problems.is_empty(),
        "{} invalid claim(s) in {}:\n{}",
        problems.len(),
        claims::data_path().display(),
        problems.join("\n")
    );
}

#[test]
fn results_md_is_up_to_date() {
    let want = claims::render().unwrap_or_else(|e| panic!("{e}"));
    let path = claims::results_path();
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    if have != want {
        let (n, a, b) = have
            .lines()
            .zip(want.lines())
            .enumerate()
            .find(|(_, (a, b))| a != b)
            .map(|(i, (a, b))| (i + 1, a.to_string(), b.to_string()))
            .unwrap_or_else(|| {
                let n = have.lines().count().min(want.lines().count()) + 1;
                (n, "(end of file)".into(), "(end of file)".into())
            });
        panic!(
            "{} is stale (first difference at line {n}):\n  committed: {a}\n  generated: {b}\n\
             Regenerate it with `cargo xtask claims` and commit the result.",
            path.display()
        );
    }
}

#[test]
fn the_checker_rejects_bad_claims() {
    // The validator must be able to fail: a claim with every kind of error.
    let entries = regression::load().expect("regression.json readable");
    let good: claims::Claim = serde_json::from_value(serde_json::json!({
        "id": "planar.q_star", "claim": "critical wavenumber", "where": "Eq. qkcrit",
        "paper": "q̃* = 3", "paper_value": 3.0, "regression": "planar.q_star",
        "test": "crates/elastocap-dispersion/tests/it/planar.rs::critical_point_is_3_and_1_over_27",
        "status": "reproduced", "correction": null, "scene": "fig2e", "note": "closed form"
    }))
    .expect("a valid claim parses");
    assert!(claims::validate(std::slice::from_ref(&good), &entries).is_empty());
    let mut bad = good.clone();
    bad.regression = Some("no.such.check".into());
    bad.scene = Some("fig9z".into());
    bad.correction = Some("no-such-heading".into());
    bad.test = Some("tests/tests/claims.rs::no_such_test".into());
    bad.where_ = "Appendix Z".into();
    let problems = claims::validate(&[good.clone(), bad], &entries);
    for needle in [
        "not unique",
        "no.such.check",
        "fig9z",
        "no-such-heading",
        "no_such_test",
        "Appendix Z",
    ] {
        assert!(
            problems.iter().any(|p| p.contains(needle)),
            "no problem mentions {needle}: {problems:#?}"
        );
    }
    // A status that disagrees with the numbers is caught both ways.
    let mut differs = good.clone();
    differs.status = claims::Status::Differs;
    assert!(claims::validate(&[differs], &entries)[0].contains("agrees with the paper"));
    let mut off = good;
    off.paper_value = Some(3.1);
    assert!(claims::validate(&[off], &entries)[0].contains("beyond the tolerance"));
}
