/* Race workload 1: six octaves of fBm noise mapped through a 4-knot colour spline. */
surface fbm_spline(float octaves = 6, lacunarity = 2, gain = 0.5, freq = 4;
                   color c0 = color(0.1, 0.05, 0.02), c1 = color(0.6, 0.3, 0.1),
                         c2 = color(0.9, 0.8, 0.5), c3 = color(1, 1, 0.9))
{
    point p = P * freq;
    float amp = 1, sum = 0, i;
    for (i = 0; i < octaves; i += 1) {
        sum += amp * (2 * noise(p) - 1);
        p *= lacunarity;
        amp *= gain;
    }
    float x = clamp(0.5 + 0.5 * sum, 0, 1);
    Ci = spline(x, c0, c0, c1, c2, c3, c3);
    Oi = 1;
}
