/*
 * bricks: running-bond brick wall. Mortar joints are filtered pulse trains in both
 * directions; every other row is offset by half a brick; each brick gets its own tint from
 * cellnoise of its tile index and a little noise grime; the joints are pressed in with a
 * bump along the normal.
 */
//! test run
//! args: -I include
//! light: keylight
#include "notes.h"

surface bricks(
    float Ka = 0.2, Kd = 0.8, Ks = 0.05, roughness = 0.2;
    color brickcolor = color(0.55, 0.18, 0.12), mortarcolor = color(0.6, 0.58, 0.52);
    float brickwidth = 0.25, brickheight = 0.08, mortar = 0.01, jointdepth = 0.01;
    float tintvariation = 0.3)
{
    float bw = brickwidth + mortar, bh = brickheight + mortar;
    float ss = s / bw, tt = t / bh;
    float row = whichtile(tt, 1);
    if (odd(row))
        ss += 0.5;
    float col = whichtile(ss, 1);
    float fs = fwidth(ss), ft = fwidth(tt);
    float wdu = mortar / bw, wdv = mortar / bh;
    /* Coverage of brick (not mortar) in each direction. */
    float inbrick_s = 1 - filtered_train(wdu, ss + wdu / 2, fs);
    float inbrick_t = 1 - filtered_train(wdv, tt + wdv / 2, ft);
    float brick = intersection(inbrick_s, inbrick_t);

    color tint = brickcolor * (1 + tintvariation * (float cellnoise(col, row) - 0.5));
    tint *= 0.85 + 0.3 * noise(point(s * 40, t * 40, 0));
    color base = blend(mortarcolor, tint, brick);

    normal Nn = normalize(N);
    point Pb = P - jointdepth * (1 - brick) * Nn;
    normal Nf = faceforward(normalize(calculatenormal(Pb)), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * plasticlook(Nf, V, base, Ka, Kd, Ks, roughness, color 1);
}

light keylight(float intensity = 1; color lightcolor = 1; point from = point(0, 0, -2))
{
    illuminate(from)
        Cl = intensity * lightcolor / (L . L) * 4;
}
