//! Integration tests of elastocap-dispersion (one binary; modules are added beside this file).
