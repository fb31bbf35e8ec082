//! Feature sharpening: the cylinder under surface tension (Eq. CylinderStretch) and the cone that sharpens to a cusp (Eq. cusp).
