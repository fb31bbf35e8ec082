//! Least-squares ellipsoid fit of the boundary vertices and the paper's worm/pancake test
//! (Methods, "Numerical Methods").
//!
//! After relaxing the meshed ball, "an ellipsoid is then least-squares fit to the boundary
//! vertices of the numerically relaxed mesh. The fit returns three ellipsoid axes, two of which
//! are of similar magnitude (δλ/λ < 0.1), the third of which defines λ."
//! [`fit_ellipsoid`] does the fit, [`classify`] the test.

use std::fmt;

use nalgebra::{DMatrix, DVector, Matrix3, SymmetricEigen, Vector3};

use crate::Error;

/// Relative tolerance δλ/λ under which two semi-axes count as "similar" (the paper's 0.1;
/// Methods, "Numerical Methods").
pub const PAPER_AXIS_TOL: f64 = 0.1;

/// Relative spread (c − a)/c of the semi-axes a ≤ b ≤ c under which the shape is a sphere.
///
/// The paper gives no sphere tolerance (Methods, "Numerical Methods" only states the 0.1 test for
/// a pair of axes); 1 % is our choice, well below [`PAPER_AXIS_TOL`].
pub const SPHERE_TOL: f64 = 1e-2;

/// Singular values of the (centred, scaled) design matrix below this fraction of the largest one
/// mean the points do not determine a quadric (coplanar, collinear, on a conic...).
const RANK_TOL: f64 = 1e-12;

/// Eigenvalues of the quadratic form below this fraction of the largest one are treated as zero
/// (a cylinder or paraboloid, not an ellipsoid; an axis ratio above ~1e5).
const EIGEN_TOL: f64 = 1e-10;

/// The shape class of a fitted ellipsoid under the paper's similar-axes test (Methods,
/// "Numerical Methods").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShapeClass {
    /// All three semi-axes agree within [`SPHERE_TOL`].
    Sphere,
    /// Two short similar axes and one long one: a worm, λ > 1.
    Prolate,
    /// Two long similar axes and one short one: a pancake, λ < 1.
    Oblate,
    /// No two axes similar; no λ is defined.
    Triaxial,
}

impl ShapeClass {
    /// Lower-case name, "sphere", "prolate", "oblate" or "triaxial" (a CSV column contract).
    pub fn as_str(self) -> &'static str {
        match self {
            ShapeClass::Sphere => "sphere",
            ShapeClass::Prolate => "prolate",
            ShapeClass::Oblate => "oblate",
            ShapeClass::Triaxial => "triaxial",
        }
    }
}

impl fmt::Display for ShapeClass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Result of [`fit_ellipsoid`]: the least-squares ellipsoid of a point cloud (Methods,
/// "Numerical Methods").
#[derive(Clone, Debug, PartialEq)]
pub struct EllipsoidFit {
    /// Centre of the ellipsoid.
    pub centre: [f64; 3],
    /// Semi-axes, sorted ascending.
    pub semi_axes: [f64; 3],
    /// Unit direction of each semi-axis, in the order of `semi_axes`. The sign is fixed so that
    /// the component of largest magnitude is positive.
    pub axes: [[f64; 3]; 3],
    /// RMS over the points of the radial residual: the distance from each point to the fitted
    /// surface measured along the ray from the fitted centre through the point, in the units of
    /// the points (close to the normal distance for near-spherical shapes).
    pub rms_residual: f64,
    /// Shape class by [`classify`] with [`PAPER_AXIS_TOL`].
    pub shape: ShapeClass,
    /// The stretch λ by [`classify`] with [`PAPER_AXIS_TOL`]; `None` for a triaxial shape.
    pub lambda: Option<f64>,
}

/// Least-squares fit of an ellipsoid to points in 3D (Methods, "Numerical Methods").
///
/// Fits the general quadric A x² + B y² + C z² + 2D xy + 2E xz + 2F yz + 2G x + 2H y + 2I z = 1
/// (nine unknowns, linear least squares) to the points after centring them on their mean and
/// scaling them to unit RMS radius, which keeps the problem well conditioned for any offset and
/// size; the system is solved by SVD. The quadric is accepted only if it is an ellipsoid (the
/// 3×3 quadratic form definite with the right sign); its centre, semi-axes and axis directions
/// then follow from the eigen-decomposition of the quadratic form. `shape` and `lambda` are
/// [`classify`]`(semi_axes, PAPER_AXIS_TOL)`.
///
/// Because the right-hand side is normalised to 1, a quadric through the points' mean cannot be
/// represented; for points on (or near) an ellipsoid the mean lies strictly inside it, so this
/// excludes nothing of interest.
///
/// # Errors
/// [`Error::InvalidInput`] for fewer than 9 points or a non-finite coordinate;
/// [`Error::Fit`] when the points do not determine a quadric (e.g. coplanar) or the fitted quadric
/// is not an ellipsoid (hyperboloid, cylinder, ...).
///
/// # Example
/// ```
/// use elastocap_springs::fit::{fit_ellipsoid, ShapeClass};
/// // Exact points on an ellipsoid with semi-axes (0.5, 1, 2) centred at (1, 2, 3).
/// let mut pts = Vec::new();
/// for i in 0..10 {
///     for j in 0..12 {
///         let t = std::f64::consts::PI * (i as f64 + 0.5) / 10.0;
///         let p = 2.0 * std::f64::consts::PI * j as f64 / 12.0;
///         pts.push([1.0 + 0.5 * t.sin() * p.cos(), 2.0 + t.sin() * p.sin(), 3.0 + 2.0 * t.cos()]);
///     }
/// }
/// let fit = fit_ellipsoid(&pts).unwrap();
/// for (got, want) in fit.semi_axes.iter().zip([0.5, 1.0, 2.0]) {
///     assert!((got - want).abs() < 1e-10);
/// }
/// assert!((fit.centre[2] - 3.0).abs() < 1e-10);
/// assert!((fit.axes[2][2] - 1.0).abs() < 1e-10); // the long axis is along z
/// assert_eq!(fit.shape, ShapeClass::Triaxial);
/// assert_eq!(fit.lambda, None);
/// ```
pub fn fit_ellipsoid(points: &[[f64; 3]]) -> Result<EllipsoidFit, Error> {
    let n = points.len();
    if n < 9 {
        return Err(Error::InvalidInput {
            what: format!("ellipsoid fit needs at least 9 points, got {n}"),
        });
    }
    if let Some(i) = points.iter().position(|p| p.iter().any(|x| !x.is_finite())) {
        return Err(Error::InvalidInput {
            what: format!("point {i} has a non-finite coordinate: {:?}", points[i]),
        });
    }

    // Centre and scale: the normal problem for raw coordinates far from the origin is hopeless.
    let mut mean = Vector3::zeros();
    for p in points {
        mean += Vector3::from(*p);
    }
    mean /= n as f64;
    let scale = (points
        .iter()
        .map(|p| (Vector3::from(*p) - mean).norm_squared())
        .sum::<f64>()
        / n as f64)
        .sqrt();
    if scale == 0.0 {
        return Err(Error::Fit {
            what: "all points coincide".into(),
        });
    }

    let mut design = DMatrix::zeros(n, 9);
    for (r, p) in points.iter().enumerate() {
        let q = (Vector3::from(*p) - mean) / scale;
        let (x, y, z) = (q.x, q.y, q.z);
        let row = [
            x * x,
            y * y,
            z * z,
            2.0 * x * y,
            2.0 * x * z,
            2.0 * y * z,
            2.0 * x,
            2.0 * y,
            2.0 * z,
        ];
        for (c, v) in row.into_iter().enumerate() {
            design[(r, c)] = v;
        }
    }
    let svd = design.svd(true, true);
    let s_max = svd.singular_values.max();
    let s_min = svd.singular_values.min();
    if s_min <= RANK_TOL * s_max {
        return Err(Error::Fit {
            what: format!(
                "points do not determine a quadric (coplanar or otherwise degenerate): \
                 singular value ratio {:e}",
                s_min / s_max
            ),
        });
    }
    let u = svd
        .solve(&DVector::from_element(n, 1.0), 0.0)
        .map_err(|e| Error::Fit {
            what: format!("least-squares solve failed: {e}"),
        })?;

    // Quadric q^T M q + 2 g^T q + f = 0 with f = -1, in scaled coordinates.
    let m = Matrix3::new(u[0], u[3], u[4], u[3], u[1], u[5], u[4], u[5], u[2]);
    let g = Vector3::new(u[6], u[7], u[8]);
    let eig = SymmetricEigen::new(m);
    let ev = eig.eigenvalues;
    let ev_max = ev.abs().max();
    if !(ev_max.is_finite() && ev.iter().all(|l| l.abs() > EIGEN_TOL * ev_max)) {
        return Err(Error::Fit {
            what: format!(
                "quadric is degenerate (cylinder or paraboloid): eigenvalues {:?}",
                ev.as_slice()
            ),
        });
    }
    // Centre c = -M^{-1} g; then (q - c)^T M (q - c) = k with k = g^T M^{-1} g + 1.
    let minv_g = eig.eigenvectors
        * ev.map(|l| 1.0 / l)
            .component_mul(&(eig.eigenvectors.transpose() * g));
    let c = -minv_g;
    let k = g.dot(&minv_g) + 1.0;
    // Semi-axis² = k / eigenvalue; all must be positive for a real ellipsoid.
    let sq = ev.map(|l| k / l);
    if !sq.iter().all(|s| *s > 0.0 && s.is_finite()) {
        return Err(Error::Fit {
            what: format!(
                "fitted quadric is not an ellipsoid (hyperboloid or imaginary): \
                 eigenvalues {:?}, k = {k:e}",
                ev.as_slice()
            ),
        });
    }

    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| sq[i].total_cmp(&sq[j]));
    let centre = mean + c * scale;
    let mut semi_axes = [0.0; 3];
    let mut axes = [[0.0; 3]; 3];
    for (slot, &i) in order.iter().enumerate() {
        semi_axes[slot] = sq[i].sqrt() * scale;
        let mut e: Vector3<f64> = eig.eigenvectors.column(i).normalize();
        // Deterministic sign: largest-magnitude component positive.
        if e[e.iamax()] < 0.0 {
            e = -e;
        }
        axes[slot] = [e.x, e.y, e.z];
    }

    // Radial residual |d| - r(d̂): r(û) = 1 / sqrt(Σ (û·e_i / a_i)²) is the ellipsoid radius along û.
    let sum_sq: f64 = points
        .iter()
        .map(|p| {
            let d = Vector3::from(*p) - centre;
            let len = d.norm();
            if len == 0.0 {
                return semi_axes[0] * semi_axes[0];
            }
            let inv_r2: f64 = (0..3)
                .map(|s| (d.dot(&Vector3::from(axes[s])) / (len * semi_axes[s])).powi(2))
                .sum();
            (len - inv_r2.sqrt().recip()).powi(2)
        })
        .sum();
    let rms_residual = (sum_sq / n as f64).sqrt();

    let centre = [centre.x, centre.y, centre.z];
    if !(centre.iter().chain(&semi_axes).all(|x| x.is_finite()) && rms_residual.is_finite()) {
        return Err(Error::Fit {
            what: "non-finite ellipsoid parameters".into(),
        });
    }
    let (shape, lambda) = classify(semi_axes, PAPER_AXIS_TOL);
    Ok(EllipsoidFit {
        centre,
        semi_axes,
        axes,
        rms_residual,
        shape,
        lambda,
    })
}

/// Classify semi-axes as sphere, worm or pancake by the paper's similar-axes test and read off
/// the stretch λ (Methods, "Numerical Methods": two axes similar, δλ/λ < `tol`, the third
/// defines λ).
///
/// With the axes sorted a ≤ b ≤ c (they need not be sorted on input), two axes x, y are similar
/// when |x − y| / max(x, y) < `tol`. λ is the odd axis over the radius (abc)^{1/3} of the
/// equal-volume sphere, which is the stretch of a volume-preserving uniaxial ellipsoid with
/// axes (λ, λ^{-1/2}, λ^{-1/2}) R, the parametrisation of the paper's continuum theory.
///
/// - [`ShapeClass::Sphere`] when (c − a)/c < min([`SPHERE_TOL`], `tol`) (the paper gives no sphere
///   tolerance). λ is then reported for the axis farthest from the middle one: c/(abc)^{1/3} if
///   c − b > b − a, else a/(abc)^{1/3} (so exactly 1 for an exact sphere).
/// - [`ShapeClass::Prolate`] when a, b are similar: λ = c/(abc)^{1/3} ≥ 1.
/// - [`ShapeClass::Oblate`] when b, c are similar: λ = a/(abc)^{1/3} ≤ 1.
/// - If both pairs are similar (large `tol`), the pair with the smaller relative difference wins
///   (prolate on a tie).
/// - [`ShapeClass::Triaxial`] with λ = `None` otherwise, and also for non-finite or non-positive
///   axes or a NaN `tol`: a triaxial shape is never forced into a λ.
///
/// # Example
/// ```
/// use elastocap_springs::fit::{classify, ShapeClass, PAPER_AXIS_TOL};
/// let l: f64 = 1.5;
/// let (shape, lambda) = classify([l.powf(-0.5), l, l.powf(-0.5)], PAPER_AXIS_TOL);
/// assert_eq!(shape, ShapeClass::Prolate);
/// assert!((lambda.unwrap() - 1.5).abs() < 1e-12);
/// ```
pub fn classify(semi_axes: [f64; 3], tol: f64) -> (ShapeClass, Option<f64>) {
    if !semi_axes.iter().all(|x| x.is_finite() && *x > 0.0) {
        return (ShapeClass::Triaxial, None);
    }
    let mut s = semi_axes;
    s.sort_by(f64::total_cmp);
    let [a, b, c] = s;
    let radius = (a * b * c).cbrt();
    let rel = |x: f64, y: f64| (y - x) / y; // x <= y
    if rel(a, c) < SPHERE_TOL.min(tol) {
        let odd = if c - b > b - a { c } else { a };
        return (ShapeClass::Sphere, Some(odd / radius));
    }
    let (ab, bc) = (rel(a, b), rel(b, c));
    match (ab < tol, bc < tol) {
        (true, true) if ab <= bc => (ShapeClass::Prolate, Some(c / radius)),
        (true, true) => (ShapeClass::Oblate, Some(a / radius)),
        (true, false) => (ShapeClass::Prolate, Some(c / radius)),
        (false, true) => (ShapeClass::Oblate, Some(a / radius)),
        (false, false) => (ShapeClass::Triaxial, None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// `n` random points on the ellipsoid with semi-axes `ax` (along x, y, z before rotation),
    /// rotated by `rot` and translated by `t`; only points with unit-sphere z >= `zmin`.
    fn ellipsoid_points(
        n: usize,
        ax: [f64; 3],
        rot: &Rotation3<f64>,
        t: Vector3<f64>,
        zmin: f64,
        seed: u64,
    ) -> Vec<[f64; 3]> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                // Uniform on the sphere (restricted to z >= zmin): z uniform, azimuth uniform.
                let z = zmin + (1.0 - zmin) * rng.random::<f64>();
                let phi = 2.0 * std::f64::consts::PI * rng.random::<f64>();
                let r = (1.0 - z * z).sqrt();
                let p = Vector3::new(ax[0] * r * phi.cos(), ax[1] * r * phi.sin(), ax[2] * z);
                let q = rot * p + t;
                [q.x, q.y, q.z]
            })
            .collect()
    }

    fn rot() -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(1.0, -2.0, 0.5)), 0.8)
    }

    /// Max relative axis error and max direction error (up to sign) against the truth.
    fn errors(fit: &EllipsoidFit, ax: [f64; 3], rot: &Rotation3<f64>) -> (f64, f64) {
        // `ax` is sorted ascending in the tests, so fit axis s belongs to body axis s.
        let mut ea: f64 = 0.0;
        let mut ed: f64 = 0.0;
        for s in 0..3 {
            ea = ea.max((fit.semi_axes[s] - ax[s]).abs() / ax[s]);
            let truth = rot.matrix().column(s).into_owned();
            let got = Vector3::from(fit.axes[s]);
            ed = ed.max((got - truth).norm().min((got + truth).norm()));
        }
        (ea, ed)
    }

    #[test]
    fn exact_points_rotated_translated() {
        let ax = [0.7, 1.0, 1.3];
        let (r, t) = (rot(), Vector3::new(0.3, -1.2, 2.0));
        let pts = ellipsoid_points(500, ax, &r, t, -1.0, 1);
        let fit = fit_ellipsoid(&pts).unwrap();
        let (ea, ed) = errors(&fit, ax, &r);
        assert!(ea < 1e-10, "axis error {ea:e}");
        assert!(ed < 1e-10, "direction error {ed:e}");
        assert!((Vector3::from(fit.centre) - t).norm() < 1e-10);
        assert!(fit.rms_residual < 1e-10, "{:e}", fit.rms_residual);
        for e in fit.axes {
            assert!((Vector3::from(e).norm() - 1.0).abs() < 1e-14);
        }
        assert_eq!(fit.shape, ShapeClass::Triaxial);
        assert_eq!(fit.lambda, None);
    }

    #[test]
    fn noisy_points() {
        let ax = [0.7, 1.0, 1.3];
        let (r, t) = (rot(), Vector3::new(0.3, -1.2, 2.0));
        let mut pts = ellipsoid_points(500, ax, &r, t, -1.0, 2);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for p in &mut pts {
            for x in p.iter_mut() {
                *x += 1e-3 * (2.0 * rng.random::<f64>() - 1.0);
            }
        }
        let fit = fit_ellipsoid(&pts).unwrap();
        let (ea, ed) = errors(&fit, ax, &r);
        assert!(ea < 1e-3, "axis error {ea:e}");
        assert!(ed < 2e-3, "direction error {ed:e}");
        // Uniform noise of half-width 1e-3 has RMS 1e-3/sqrt(3) per coordinate.
        assert!(
            fit.rms_residual > 2e-4 && fit.rms_residual < 1e-3,
            "{:e}",
            fit.rms_residual
        );
    }

    #[test]
    fn partial_cap() {
        // Only the caps z > zmin of the unit-sphere parametrisation (35 % down to 5 % of it).
        let ax = [0.7, 1.0, 1.3];
        let r = rot();
        for zmin in [0.3, 0.7, 0.9] {
            let pts = ellipsoid_points(500, ax, &r, Vector3::new(0.1, 0.2, 0.3), zmin, 4);
            let fit = fit_ellipsoid(&pts).unwrap();
            let (ea, ed) = errors(&fit, ax, &r);
            assert!(ea < 1e-10, "zmin {zmin}: axis error {ea:e}");
            assert!(ed < 1e-10, "zmin {zmin}: direction error {ed:e}");
        }
    }

    #[test]
    fn large_offset_is_well_conditioned() {
        let ax = [0.7, 1.0, 1.3];
        let (r, t) = (rot(), Vector3::new(1e3, -1e3, 1e3));
        let pts = ellipsoid_points(500, ax, &r, t, -1.0, 5);
        let fit = fit_ellipsoid(&pts).unwrap();
        let (ea, ed) = errors(&fit, ax, &r);
        // Coordinates carry ~1e3 * 1e-16 absolute rounding, so ~1e-13 is the floor.
        assert!(ea < 1e-11, "axis error {ea:e}");
        assert!(ed < 1e-11, "direction error {ed:e}");
        assert!((Vector3::from(fit.centre) - t).norm() < 1e-10);
        assert!(fit.rms_residual < 1e-11);
    }

    #[test]
    fn fit_classifies_worm_and_pancake() {
        let r = rot();
        let fit = fit_ellipsoid(&ellipsoid_points(
            500,
            [0.85, 0.85, 1.4],
            &r,
            Vector3::zeros(),
            -1.0,
            6,
        ))
        .unwrap();
        assert_eq!(fit.shape, ShapeClass::Prolate);
        let want = 1.4 / (1.4f64 * 0.85 * 0.85).cbrt();
        assert!((fit.lambda.unwrap() - want).abs() < 1e-10);
        let fit = fit_ellipsoid(&ellipsoid_points(
            500,
            [0.6, 1.3, 1.3],
            &r,
            Vector3::zeros(),
            -1.0,
            7,
        ))
        .unwrap();
        assert_eq!(fit.shape, ShapeClass::Oblate);
        let want = 0.6 / (0.6f64 * 1.3 * 1.3).cbrt();
        assert!((fit.lambda.unwrap() - want).abs() < 1e-10);
    }

    #[test]
    fn classify_closed_forms() {
        let l: f64 = 1.5;
        let (s, lam) = classify([l, l.powf(-0.5), l.powf(-0.5)], PAPER_AXIS_TOL);
        assert_eq!(s, ShapeClass::Prolate);
        assert!((lam.unwrap() - 1.5).abs() < 1e-12);
        let l: f64 = 0.6;
        let (s, lam) = classify([l.powf(-0.5), l, l.powf(-0.5)], PAPER_AXIS_TOL);
        assert_eq!(s, ShapeClass::Oblate);
        assert!((lam.unwrap() - 0.6).abs() < 1e-12);

        let (s, lam) = classify([1.4, 0.85, 0.85], PAPER_AXIS_TOL);
        assert_eq!(s, ShapeClass::Prolate);
        assert!((lam.unwrap() - 1.4 / (1.4f64 * 0.85 * 0.85).cbrt()).abs() < 1e-15);
        let (s, lam) = classify([1.3, 0.6, 1.3], PAPER_AXIS_TOL);
        assert_eq!(s, ShapeClass::Oblate);
        assert!((lam.unwrap() - 0.6 / (0.6f64 * 1.3 * 1.3).cbrt()).abs() < 1e-15);

        // Sphere: exact gives 1; otherwise the axis farthest from the middle one.
        assert_eq!(
            classify([2.0; 3], PAPER_AXIS_TOL),
            (ShapeClass::Sphere, Some(1.0))
        );
        let (s, lam) = classify([1.0, 1.001, 1.005], PAPER_AXIS_TOL);
        assert_eq!(s, ShapeClass::Sphere);
        assert!((lam.unwrap() - 1.005 / (1.001f64 * 1.005).cbrt()).abs() < 1e-15);
        let (s, lam) = classify([1.0, 1.004, 1.005], PAPER_AXIS_TOL);
        assert_eq!(s, ShapeClass::Sphere);
        assert!((lam.unwrap() - 1.0 / (1.004f64 * 1.005).cbrt()).abs() < 1e-15);

        assert_eq!(
            classify([0.7, 1.0, 1.3], PAPER_AXIS_TOL),
            (ShapeClass::Triaxial, None)
        );
        // Both pairs similar at a large tolerance: the closer pair wins.
        assert_eq!(classify([0.95, 1.0, 1.2], 0.2).0, ShapeClass::Prolate);
        assert_eq!(classify([0.9, 1.0, 1.05], 0.2).0, ShapeClass::Oblate);
        // Boundary of the paper's test: 0.09 relative difference is similar, 0.11 is not.
        assert_eq!(classify([0.91, 1.0, 1.5], 0.1).0, ShapeClass::Prolate);
        assert_eq!(classify([0.89, 1.0, 1.5], 0.1).0, ShapeClass::Triaxial);
        // Invalid axes are never given a λ.
        assert_eq!(
            classify([f64::NAN, 1.0, 1.0], 0.1),
            (ShapeClass::Triaxial, None)
        );
        assert_eq!(classify([0.0, 1.0, 1.0], 0.1), (ShapeClass::Triaxial, None));
    }

    #[test]
    fn shape_strings() {
        let all = [
            ShapeClass::Sphere,
            ShapeClass::Prolate,
            ShapeClass::Oblate,
            ShapeClass::Triaxial,
        ];
        let names: Vec<String> = all.iter().map(|s| s.to_string()).collect();
        assert_eq!(names, ["sphere", "prolate", "oblate", "triaxial"]);
        assert_eq!(ShapeClass::Oblate.as_str(), "oblate");
    }

    #[test]
    fn plane_is_rejected() {
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let pts: Vec<[f64; 3]> = (0..200)
            .map(|_| {
                let (x, y) = (rng.random::<f64>(), rng.random::<f64>());
                [x, y, 0.3 * x - 0.2 * y + 1.0]
            })
            .collect();
        assert!(matches!(fit_ellipsoid(&pts), Err(Error::Fit { .. })));
    }

    #[test]
    fn hyperboloid_and_cylinder_are_rejected() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut hyp = Vec::new();
        let mut cyl = Vec::new();
        for _ in 0..300 {
            let u = 2.0 * rng.random::<f64>() - 1.0;
            let phi = 2.0 * std::f64::consts::PI * rng.random::<f64>();
            // One-sheet hyperboloid x²/0.8² + y²/1.1² − z²/0.5² = 1.
            hyp.push([
                0.8 * u.cosh() * phi.cos(),
                1.1 * u.cosh() * phi.sin(),
                0.5 * u.sinh() + 0.2,
            ]);
            cyl.push([phi.cos(), 0.5 * phi.sin(), u]);
        }
        for pts in [hyp, cyl] {
            match fit_ellipsoid(&pts) {
                Err(Error::Fit { what }) => assert!(what.contains("quadric"), "{what}"),
                other => panic!("expected a fit error, got {other:?}"),
            }
        }
    }

    #[test]
    fn invalid_input() {
        let r = rot();
        let pts = ellipsoid_points(8, [0.7, 1.0, 1.3], &r, Vector3::zeros(), -1.0, 10);
        assert!(matches!(
            fit_ellipsoid(&pts),
            Err(Error::InvalidInput { .. })
        ));
        let mut pts = ellipsoid_points(50, [0.7, 1.0, 1.3], &r, Vector3::zeros(), -1.0, 10);
        pts[17][1] = f64::NAN;
        assert!(matches!(
            fit_ellipsoid(&pts),
            Err(Error::InvalidInput { .. })
        ));
        pts[17][1] = f64::INFINITY;
        assert!(matches!(
            fit_ellipsoid(&pts),
            Err(Error::InvalidInput { .. })
        ));
        assert!(matches!(
            fit_ellipsoid(&[[1.0; 3]; 20]),
            Err(Error::Fit { .. })
        ));
    }
}
