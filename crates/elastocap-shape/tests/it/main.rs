//! Integration tests of elastocap-shape (one binary; modules are added beside this file).

mod cylinder;
mod derivatives;
mod energy;
mod minima;
mod phase;
mod plugin;
mod quadrature;
