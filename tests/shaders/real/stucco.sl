/*
 * stucco: a plaster wall's lumps, an fBm of the shading point thresholded into plateaus,
 * displaced along the normal; the normal is recomputed with calculatenormal.
 */
//! test run
//! vars: P,N
//! args: -I include
#include "noises.h"

displacement stucco(float Km = 0.05, octaves = 4, freq = 3, threshold = 0.1;
                    string space = "shader")
{
    point Psh = transform(space, P) * freq;
    float size = filterwidthp(Psh);
    float magnitude = fBm(Psh, size, octaves, 2, 0.6);
    /* Only the tops of the lumps stand out; the rest is flat plaster. */
    magnitude = smoothstep(threshold, threshold + 0.4, magnitude);
    vector Nn = normalize(N);
    P += Km * magnitude * Nn;
    N = calculatenormal(P);
}
