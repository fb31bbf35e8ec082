//! The planar active elastocapillary half-space (Methods, "Waves and instabilities in an active elastocapillary half space").
