/*
 * vignette: an imager that darkens the corners of the frame, applies an exposure and a
 * gamma, adds a soft flare from the frame's centre, and optionally tints the result sepia. The look is picked by a string parameter
 * compared with ==.
 */
//! test run
//! vars: Ci,alpha
// At the frame's centre (6, 3), u = v = 0.5: no vignette, the full flare 0.3 * flarecolor
// times exposure 1.2, sepia of luminance 0.32688 (0.3498, 0.2419, 0.1406), to the power 1/2.2.
//! at: 6,3 Ci = 0.620331, 0.524599, 0.409885 tol 1e-5
imager vignette(float strength = 0.6, radius = 0.7, exposure = 1.2, gamma = 2.2, flare = 0.3;
                color flarecolor = color(1, 0.9, 0.7);
                string look = "sepia")
{
    float dx = u - 0.5, dy = v - 0.5;
    float r = sqrt(dx * dx + dy * dy) / 0.7071;
    float falloff = 1 - strength * smoothstep(radius, 1, r);
    color c = (Ci + flare * flarecolor * (1 - smoothstep(0, 0.8, r))) * exposure * falloff;
    if (look == "sepia") {
        float lum = 0.3 * comp(c, 0) + 0.59 * comp(c, 1) + 0.11 * comp(c, 2);
        c = lum * color(1.07, 0.74, 0.43);
    } else if (look == "mono")
        c = (comp(c, 0) + comp(c, 1) + comp(c, 2)) / 3;
    float invg = 1 / gamma;
    setcomp(c, 0, pow(clamp(comp(c, 0), 0, 1), invg));
    setcomp(c, 1, pow(clamp(comp(c, 1), 0, 1), invg));
    setcomp(c, 2, pow(clamp(comp(c, 2), 0, 1), invg));
    Ci = c;
}
