// A lane's filter region (four corners, in the order of include/sljit/texture.h) reduced to
// what OIIO filters with: a centre and the two axis vectors of the footprint.
#pragma once

#include "sljit/texture.h"

#include <cmath>

namespace sljit::tex {

struct Footprint2 {
    float s, t;       // centre
    float dsdx, dtdx; // the u axis: from the edge (c0, c3) to the edge (c1, c2)
    float dsdy, dtdy; // the v axis: from the edge (c0, c1) to the edge (c3, c2)
};

struct Footprint3 {
    float x[3];  // centre
    float dx[3]; // u axis
    float dy[3]; // v axis
};

// The quadrilateral's centre is the mean of its corners; each axis the mean of the two
// opposite edges that run along it, which is exact for a parallelogram (the case of
// corners made from derivatives) and the best parallelogram fit otherwise.
inline Footprint2 footprint(const TextureQuad& q, size_t i) {
    const float s0 = q.s[0][i], s1 = q.s[1][i], s2 = q.s[2][i], s3 = q.s[3][i];
    const float t0 = q.t[0][i], t1 = q.t[1][i], t2 = q.t[2][i], t3 = q.t[3][i];
    return {((s0 + s1) + (s2 + s3)) * 0.25f, ((t0 + t1) + (t2 + t3)) * 0.25f,
            ((s1 - s0) + (s2 - s3)) * 0.5f,  ((t1 - t0) + (t2 - t3)) * 0.5f,
            ((s3 - s0) + (s2 - s1)) * 0.5f,  ((t3 - t0) + (t2 - t1)) * 0.5f};
}

inline Footprint3 footprint(const VectorQuad& q, size_t i) {
    Footprint3 f;
    const float* const* axes[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) {
        const float c0 = axes[a][0][i], c1 = axes[a][1][i], c2 = axes[a][2][i], c3 = axes[a][3][i];
        f.x[a] = ((c0 + c1) + (c2 + c3)) * 0.25f;
        f.dx[a] = ((c1 - c0) + (c2 - c3)) * 0.5f;
        f.dy[a] = ((c3 - c0) + (c2 - c1)) * 0.5f;
    }
    return f;
}

} // namespace sljit::tex
