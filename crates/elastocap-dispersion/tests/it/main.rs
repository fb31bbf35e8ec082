//! Integration tests of elastocap-dispersion (one binary; modules are added beside this file).
mod planar;
mod planar_ext;
mod sphere;
