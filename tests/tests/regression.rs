//! The regression suite as a test: the same checker as `cargo xtask regress`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

#[test]
fn every_regression_value_is_reproduced() {
    let outcomes = elastocap_tests::regression::run(&[]).expect("regression.json readable");
    let failed: Vec<_> = outcomes.iter().filter(|o| !o.pass).collect();
    assert!(
        failed.is_empty(),
        "{} of {} regression checks failed:\n{:#?}",
        failed.len(),
        outcomes.len(),
        failed
    );
}

#[test]
fn no_regression_id_is_defined_twice() {
    assert_eq!(
        elastocap_tests::regression::duplicate_ids(),
        Vec::<&str>::new()
    );
}
