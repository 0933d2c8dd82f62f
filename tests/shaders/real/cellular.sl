/*
 * cellular: Worley cell patterns. A function returns the two nearest feature-point
 * distances through output parameters, searching the 3x3x3 neighbouring cells (one
 * jittered feature point per cell, from cellnoise); the surface shades cell interiors by
 * F1 and draws borders where F2 - F1 is small: leopard-like spots or flagstones.
 */
//! test run
//! light: fill
void voronoi_f1f2(point p; float jitter; output float f1, f2; output point pos1)
{
    point cell = point(floor(xcomp(p)), floor(ycomp(p)), floor(zcomp(p)));
    float i, j, k;
    f1 = 1000;
    f2 = 1000;
    pos1 = cell;
    for (i = -1; i <= 1; i += 1)
        for (j = -1; j <= 1; j += 1)
            for (k = -1; k <= 1; k += 1) {
                point c = cell + vector(i, j, k);
                point feature = c + jitter * (point cellnoise(c) - 0.5) + 0.5;
                float d = distance(p, feature);
                if (d < f1) {
                    f2 = f1;
                    f1 = d;
                    pos1 = feature;
                } else if (d < f2) {
                    f2 = d;
                }
            }
}

surface cellular(
    float Ka = 0.2, Kd = 0.8, frequency = 5, jitter = 1, borderwidth = 0.08;
    color spotcolor = color(0.25, 0.15, 0.05), groundcolor = color(0.85, 0.65, 0.3);
    color bordercolor = color(0.1, 0.07, 0.03))
{
    point PP = transform("shader", P) * frequency;
    float f1, f2;
    point nearest;
    voronoi_f1f2(PP, jitter, f1, f2, nearest);
    float border = 1 - smoothstep(0, borderwidth, f2 - f1);
    color cellshade = mix(spotcolor, groundcolor, smoothstep(0.2, 0.6, f1));
    cellshade *= 0.8 + 0.4 * float cellnoise(nearest);
    color base = mix(cellshade, bordercolor, border);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * base * (Ka * ambient() + Kd * diffuse(Nf));
}

light fill(float intensity = 1; point from = point(0, 0, -3))
{
    illuminate(from)
        Cl = intensity * 9 / (L . L);
}
