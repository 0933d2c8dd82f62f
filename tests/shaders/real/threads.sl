/*
 * threads: screw threads along t, as the RenderMan Companion's displacement example does
 * it: a sine profile of the thread, squared off near the crests, fading out toward both
 * ends of the screw.
 */
//! test run
//! vars: P,N
displacement threads(float Km = 0.1, frequency = 5, phase = 0, offset = 0, dampzone = 0.05)
{
    float magnitude = (sin(PI * 2 * (t * frequency + s + phase)) + offset) * Km;
    /* Flatten the crests a little: real threads are not sinusoidal. */
    magnitude = clamp(magnitude, -0.8 * Km, 0.8 * Km);
    if (t > (1 - dampzone))
        magnitude *= (1 - t) / dampzone;
    else if (t < dampzone)
        magnitude *= t / dampzone;
    P += normalize(N) * magnitude;
    N = calculatenormal(P);
}
