/*
 * hammered: hammered metal: overlapping round dents, one per cell of a jittered grid (the
 * nearest cell centre from patterns.h's Voronoi search), each a spherical cap pressed in,
 * plus a little turbulence of the metal itself. Displaces P and recomputes N.
 */
//! test run
//! vars: P,N
//! args: -I include
#include "patterns.h"
#include "noises.h"

displacement hammered(float Km = 0.02, freq = 8, jitter = 0.8, roughamp = 0.1;
                      string space = "shader")
{
    point PP = transform(space, P) * freq;
    float f1, f2;
    point centre;
    voronoi_f1f2(PP, jitter, f1, centre, f2);
    /* A cap that reaches the edge between the two nearest cells. */
    float edge = (f1 + f2) / 2;
    float x = clamp(f1 / max(edge, 1e-4), 0, 1);
    float dent = -(sqrt(1 - x * x) - 0.2);
    float rough = roughamp * turbulence(PP * 4, filterwidthp(PP * 4), 3, 2, 0.5);
    P += Km * (dent + rough) * normalize(N);
    N = calculatenormal(P);
}
