//! The spherical active elastocapillary droplet (Methods, "Linear instability and shape change in an active elastocapillary droplet").
