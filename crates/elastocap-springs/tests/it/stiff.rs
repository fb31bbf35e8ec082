//! Stiff and extreme cases (filled in with the solver).
