/*
 * glow: a halo around a light bulb, on a sphere or card surrounding it: brightest where
 * the view looks straight through the surface at its centre, falling off as a power of the
 * facing ratio; transparent elsewhere, and added to whatever is behind.
 */
//! test run
//! vars: Ci,Oi
// At the centre (6, 3) the view looks straight along N: falloff 1, Oi 1, Ci the glow colour.
//! at: 6,3 Oi = 1, 1, 1
//! at: 6,3 Ci = 1, 0.8, 0.5
surface glow(float attenuation = 2, Kg = 1; color glowcolor = color(1, 0.8, 0.5))
{
    float falloff = normalize(N) . normalize(-I);
    falloff = pow(abs(falloff), attenuation);
    Oi = falloff;
    Ci = Kg * glowcolor * Oi;
}
