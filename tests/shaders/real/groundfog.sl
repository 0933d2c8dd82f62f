/*
 * groundfog: a volume (atmosphere) of fog that is thick near the ground and thins with
 * height: the optical depth along the ray is integrated in closed form for an exponential
 * height falloff, so no march is needed; the fog colour is lighter toward the horizon.
 */
//! test run
//! vars: Ci,Oi
volume groundfog(float density = 1.5, falloff = 2, groundheight = -0.5;
                 color fogcolor = color(0.7, 0.75, 0.8), horizoncolor = color(0.9, 0.9, 0.85))
{
    point Pw = transform("world", P);
    point Ew = transform("world", P - I);
    float h0 = ycomp(Ew) - groundheight, h1 = ycomp(Pw) - groundheight;
    float len = length(I);
    float dh = h1 - h0;
    /* The integral of density * exp(-falloff * h) along a straight ray from h0 to h1. */
    float tau;
    if (abs(dh) < 1e-4)
        tau = density * exp(-falloff * h0) * len;
    else
        tau = density * len * (exp(-falloff * h0) - exp(-falloff * h1)) / (falloff * dh);
    float fogamount = 1 - exp(-tau);
    float horizon = 1 - abs(ycomp(normalize(I)));
    color fc = mix(fogcolor, horizoncolor, horizon);
    Ci = mix(Ci, fc, fogamount);
    Oi = mix(Oi, color 1, fogamount);
}
