//! The continuation (filled in with the solver).
