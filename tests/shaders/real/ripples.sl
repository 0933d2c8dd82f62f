/*
 * ripples: waves spreading from a few drops on a water surface. Each drop's ring is a
 * damped cosine of the distance from it; the centres are an array of points. Bends the
 * normal only (bump mapping), keeping P.
 */
//! test run
//! vars: P,N
displacement ripples(float Km = 0.02, wavelength = 0.08, damping = 4;
                     float ndrops = 3)
{
    point centres[3] = { point(0.3, 0.4, 0), point(0.7, 0.6, 0), point(0.5, 0.15, 0) };
    float phases[3] = { 0, 0.3, 0.7 };
    point here = point(s, t, 0);
    float height = 0;
    uniform float i;
    for (i = 0; i < min(ndrops, 3); i += 1) {
        float d = distance(here, centres[i]);
        height += exp(-damping * d) * cos(2 * PI * (d / wavelength - phases[i]));
    }
    point Pbumped = P + Km * height * normalize(N);
    N = calculatenormal(Pbumped);
}
