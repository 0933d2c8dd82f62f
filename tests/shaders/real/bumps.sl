/*
 * bumps: round bumps on a jittered grid, one per cell of (s, t): the height is a smooth
 * dome inside each bump's radius, with a random radius and height per cell. Displaces P
 * (or only bends N when `truedisp` is 0) and recomputes the normal.
 */
//! test run
//! vars: P,N
//! args: -I include
#include "notes.h"

displacement bumps(
    float Km = 0.02, frequency = 6, radius = 0.35, jitter = 0.6;
    float truedisp = 1)
{
    float ss = s * frequency, tt = t * frequency;
    float cs = whichtile(ss, 1), ct = whichtile(tt, 1);
    float height = 0;
    float i, j;
    /* The bump of a neighbouring cell can reach into this one. */
    for (i = -1; i <= 1; i += 1) {
        for (j = -1; j <= 1; j += 1) {
            point cell = point(cs + i, ct + j, 0);
            vector off = vector cellnoise(cell) - 0.5;
            float cx = cs + i + 0.5 + jitter * xcomp(off);
            float cy = ct + j + 0.5 + jitter * ycomp(off);
            float r = radius * (0.6 + 0.8 * float cellnoise(cell + point(7, 3, 1)));
            float d = sqrt((ss - cx) * (ss - cx) + (tt - cy) * (tt - cy)) / r;
            if (d < 1)
                height = max(height, (1 - d * d) * (0.5 + float cellnoise(cell + 11)));
        }
    }
    normal Nn = normalize(N);
    point Pd = P + Km * height * Nn;
    if (truedisp != 0) {
        P = Pd;
        N = calculatenormal(P);
    } else {
        N = normalize(calculatenormal(Pd)) * length(N);
    }
}
