/*
 * ocean: open-sea swell as a sum of directional waves (an array of directions, wavelengths
 * and amplitudes), each a sharpened sine, plus fine capillary ripples of noise; also hands
 * the height to the surface through an output parameter for foam on the crests.
 */
//! test run
//! vars: P,N,height
displacement ocean(float Km = 0.05, ripple = 0.1, ripplefreq = 30, choppiness = 2;
                   output varying float height = 0)
{
    vector dirs[4] = { vector(1, 0, 0), vector(0.7, 0.7, 0), vector(-0.3, 1, 0), vector(0.9, -0.4, 0) };
    float wavelengths[4] = { 0.5, 0.3, 0.21, 0.13 };
    float amps[4] = { 1, 0.5, 0.3, 0.15 };
    point Pw = point(s, t, 0);
    float h = 0;
    uniform float i;
    for (i = 0; i < 4; i += 1) {
        float phase = 2 * PI * (normalize(dirs[i]) . vector(Pw)) / wavelengths[i];
        /* Sharper crests, flatter troughs. */
        float w = pow((sin(phase) + 1) / 2, choppiness) * 2 - 1;
        h += amps[i] * w;
    }
    h += ripple * (2 * noise(Pw * ripplefreq) - 1);
    height = h;
    P += Km * h * normalize(N);
    N = calculatenormal(P);
}
