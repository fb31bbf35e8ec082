//! The regression suite as a test: the same checker as `cargo xtask regress`.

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
