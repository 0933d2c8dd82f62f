/*
 * ceramictiles: square tiles with grout, built from pattern macros: which tile, where in
 * it, a box step at each edge for the tile's rounded bevel, layers composed by union and
 * intersection, each tile's colour varied by cellnoise of its index, and the grout pressed
 * in by bending the normal.
 */
//! test run
//! args: -I include
//! light: lamp
#include "patterns.h"
#include "filterwidth.h"

surface ceramictiles(float Ka = 1, Kd = 0.7, Ks = 0.4, roughness = 0.08;
                     float tilesize = 0.2, groutwidth = 0.02, bevel = 0.03, groutdepth = 0.4;
                     color tilecolor = color(0.6, 0.75, 0.8), groutcolor = color(0.3, 0.3, 0.28);
                     float colorvariation = 0.2)
{
    float ss = s / tilesize, tt = t / tilesize;
    float col = whichtile(ss, 1), row = whichtile(tt, 1);
    float fs = repeat(ss, 1), ft = repeat(tt, 1);
    float gw = groutwidth / tilesize / 2, bw = bevel / tilesize;
    /* Tile coverage in each direction, a bevel ramp inside the grout line. */
    float ins = boxstep(gw, gw + bw, fs) * (1 - boxstep(1 - gw - bw, 1 - gw, fs));
    float int_ = boxstep(gw, gw + bw, ft) * (1 - boxstep(1 - gw - bw, 1 - gw, ft));
    float tile = intersection(ins, int_);
    float grout = 1 - tile;
    /* Hairline cracks in some tiles: a union with a thin line across them. */
    float cracked = step(0.85, float cellnoise(col + 0.5, row + 0.5));
    float crackline = cracked * (1 - smoothstep(0, 0.02, abs(ft - fs * 0.7 - 0.1)));
    grout = union(grout, 0.5 * crackline);

    color ctile = tilecolor * (1 - colorvariation / 2 + colorvariation *
                               (color cellnoise(col + 0.5, row + 0.5)));
    color c = mix(ctile, groutcolor, grout);
    /* Bend the normal down into the grout: the height's slope in s and t. */
    float height = -groutdepth * grout * tilesize;
    normal Nn = normalize(N);
    point Pb = P + Nn * height;
    normal Nf = faceforward(normalize(calculatenormal(Pb)), I);
    Oi = Os;
    Ci = Os * (c * (Ka * ambient() + Kd * diffuse(Nf))
               + (1 - grout) * Ks * specular(Nf, -normalize(I), roughness));
}

light lamp(float intensity = 1; point from = point(-0.5, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
