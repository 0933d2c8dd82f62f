/*
 * filmgrain: an imager that adds animated grain (noise in s, t and time, stronger in the
 * mid-tones), a vignette falling off toward the corners and a little colour fringing.
 */
//! test run
//! vars: Ci,alpha
imager filmgrain(
    float grain = 0.08, grainsize = 400, vignette = 0.6, fringe = 0.02)
{
    float lum = 0.3 * comp(Ci, 0) + 0.59 * comp(Ci, 1) + 0.11 * comp(Ci, 2);
    float midtones = 4 * lum * (1 - lum);
    point gp = point(s * grainsize, t * grainsize, time * 24);
    float n = 2 * noise(gp) - 1;
    float dx = u - 0.5, dy = v - 0.5;
    float r2 = (dx * dx + dy * dy) * 2;
    float vig = 1 - vignette * smoothstep(0.2, 1, r2);
    color shifted = color(comp(Ci, 0) * (1 + fringe * r2), comp(Ci, 1), comp(Ci, 2) * (1 - fringe * r2));
    Ci = (shifted + grain * (0.5 + midtones) * n) * vig;
}
