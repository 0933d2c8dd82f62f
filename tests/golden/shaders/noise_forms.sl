/* noise_forms: every form of noise, pnoise and cellnoise (1-D to 4-D, float and triple
 * results) on the grid, scaled so the points cross many lattice cells. */
surface noise_forms(float frequency = 3.7;
                    output varying float n1 = 0; output varying float n2 = 0;
                    output varying float n3 = 0; output varying float n4 = 0;
                    output varying color c1 = 0; output varying vector v2 = 0;
                    output varying point p3 = 0; output varying color c4 = 0;
                    output varying float pn1 = 0; output varying float pn2 = 0;
                    output varying color pn3 = 0; output varying vector pn4 = 0;
                    output varying float cn1 = 0; output varying color cn2 = 0;
                    output varying float cn3 = 0; output varying vector cn4 = 0)
{
    point q = P * frequency + point (0.31, -0.17, 0.05);
    float x = xcomp(q), y = ycomp(q), w = s * 5 - t * 3;
    n1 = noise(x);
    n2 = noise(x, y);
    n3 = noise(q);
    n4 = noise(q, w);
    c1 = color noise(x);
    v2 = vector noise(x, y);
    p3 = point noise(q);
    c4 = color noise(q, w);
    pn1 = pnoise(x, 2);
    pn2 = pnoise(x, y, 3, 2);
    pn3 = color pnoise(q, point (2, 3, 4));
    pn4 = vector pnoise(q, w, point (3, 2, 1), 2);
    cn1 = cellnoise(x);
    cn2 = color cellnoise(x, y);
    cn3 = cellnoise(q);
    cn4 = vector cellnoise(q, w);
    Ci = color (n3, pn2, cn3);
    Oi = Os;
}
