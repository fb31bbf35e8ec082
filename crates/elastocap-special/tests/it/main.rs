//! Integration tests of elastocap-special (one binary; modules are added beside this file).
