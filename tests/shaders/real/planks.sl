/*
 * planks: a floor of wooden planks. Each plank (a tile in s, offset per row in t) gets its
 * own ring centre and grain from cellnoise of its index; gaps between planks are dark
 * filtered grooves. When a texture is named its first channels tint the wood.
 */
//! test run
//! args: -I include
//! light: ceiling
#include "notes.h"

surface planks(
    float Ka = 0.15, Kd = 0.7, Ks = 0.25, roughness = 0.1;
    float plankwidth = 0.1, planklength = 0.6, groove = 0.004, ringscale = 25;
    color woodlight = color(0.75, 0.55, 0.32), wooddark = color(0.45, 0.28, 0.12),
          groovecolor = color(0.05, 0.03, 0.02);
    string texname = "")
{
    float col = whichtile(s, 1 / plankwidth);
    float ss = repeat(s, 1 / plankwidth);
    float tt = t / planklength + 0.37 * col;
    float row = whichtile(tt, 1);
    tt = mod(tt, 1);
    point id = point(col, row, 0);
    float ringcx = float cellnoise(id) * 4 - 2;
    float r = sqrt((ss - ringcx) * (ss - ringcx) + 0.05 * tt) * ringscale;
    r += 0.5 * noise(point(ss * 8, tt * 30, col));
    float rings = smoothstep(0.2, 0.8, mod(r, 1));
    color base = mix(woodlight, wooddark, rings) * (0.85 + 0.3 * float cellnoise(id + 5));
    if (texname != "")
        base *= color texture(texname[0], s, t, "blur", 0.01);
    float gs = groove / plankwidth, gt = groove / planklength;
    float inwood = (1 - filtered_train(gs, ss + gs / 2, fwidth(ss) + MINWIDTH)) *
                   (1 - filtered_train(gt, tt + gt / 2, fwidth(tt) + MINWIDTH));
    base = mix(groovecolor, base, inwood);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * plasticlook(Nf, -normalize(I), base, Ka, Kd, Ks * inwood, roughness, color 1);
}

light ceiling(float intensity = 1; point from = point(0, 2, 0))
{
    illuminate(from)
        Cl = intensity * 4 / (L . L);
}
