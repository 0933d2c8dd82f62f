/* halfdiffuse: a point light that diffuse() ignores where xcomp(Ps) > split: __nondiffuse is
 * an output varying parameter computed per point (the seed: "procedurally from inside the
 * light shader"). */
light halfdiffuse(
    float intensity = 1;
    point from = point (0, 0, 0);
    float split = 0;
    output varying float __nondiffuse = 0)
{
    __nondiffuse = xcomp(Ps) > split ? 1 : 0;
    illuminate(from) {
        Cl = intensity / (L . L);
    }
}
