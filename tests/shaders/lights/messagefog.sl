/* messagefog: an atmosphere that adds the surface's Kd (surface("Kd", ...)) and the
 * displacement's height (displacement("height", ...)) to Ci: 0 for what the group lacks.
 * Its own `tint` parameter is what a surface reads with atmosphere("tint", ...). */
volume messagefog(color tint = color (0.1, 0.2, 0.3))
{
    float kd = 0, height = 0;
    float has_kd = surface("Kd", kd);
    float has_height = displacement("height", height);
    Ci = Ci + color (kd, height, has_kd + 2 * has_height);
}
