/*
 * terrain: a fractal landscape as displacement. Ridged multifractal noise in shader space:
 * each octave is 1 - |noise| squared, weighted by the previous octave so ridges stay sharp
 * and valleys smooth; the octave loop stops where the filter width says the detail would
 * alias. The normal is recomputed from the moved points.
 */
//! test run
//! vars: P,N
//! args: -I include
#include "notes.h"

displacement terrain(
    float Km = 0.3, frequency = 2, octaves = 8, lacunarity = 2.1, gain = 0.5, offset = 1;
    string space = "shader")
{
    point PP = transform(space, P) * frequency;
    float fw = max(sqrt(area(PP)), MINWIDTH);
    float signal = offset - abs(snoise(PP));
    signal *= signal;
    float height = signal, weight = 1, freq = 1;
    uniform float i;
    for (i = 1; i < octaves && freq * fw < 1; i += 1) {
        freq *= lacunarity;
        weight = clamp(signal * 2, 0, 1);
        signal = offset - abs(snoise(PP * freq));
        signal *= signal * weight;
        height += signal * pow(freq, -0.9);
    }
    normal Nn = normalize(N);
    P += Km * (height - 0.5) * Nn;
    N = calculatenormal(P);
}
