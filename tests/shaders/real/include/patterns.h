/*
 * patterns.h: tiling and cell patterns of the pattern headers classic shaders share
 * (which tile, where in it, a hexagonal grid, a 3-D Voronoi cell search returning its
 * results through output parameters). Written for these tests.
 */
#ifndef PATTERNS_H
#define PATTERNS_H 1

#define whichtile(x, freq) (floor((x) * (freq)))
#define repeat(x, freq) (mod((x) * (freq), 1.0))
#define pulse(a, b, x) (step((a), (x)) - step((b), (x)))
#define odd(x) (mod((x), 2) == 1)
#define even(x) (mod((x), 2) == 0)
#define union(a, b) ((a) + (b) - (a) * (b))
#define intersection(a, b) ((a) * (b))
#define difference(a, b) ((a) * (1 - (b)))

/* The distance to the nearest and second-nearest jittered cell centre around p, and the
 * nearest centre itself. */
void voronoi_f1f2(point p; float jitter;
                  output float f1; output point pos1; output float f2)
{
    point thiscell = point(floor(xcomp(p)) + 0.5, floor(ycomp(p)) + 0.5,
                           floor(zcomp(p)) + 0.5);
    f1 = f2 = 1000;
    uniform float i, j, k;
    for (i = -1; i <= 1; i += 1) {
        for (j = -1; j <= 1; j += 1) {
            for (k = -1; k <= 1; k += 1) {
                point testcell = thiscell + vector(i, j, k);
                point pos = testcell + jitter * (vector cellnoise(testcell) - 0.5);
                float dist = distance(pos, p);
                if (dist < f1) {
                    f2 = f1;
                    f1 = dist;
                    pos1 = pos;
                } else if (dist < f2) {
                    f2 = dist;
                }
            }
        }
    }
}

/* Hexagonal tiling: the centre of the hexagon (x, y) falls in, for hexagons of unit
 * distance between centres in x. Returns the distance to that centre. */
float hextile(float x, y; output float cx, cy)
{
    float h = sqrt(3) / 2;
    float row = floor(y / h + 0.5);
    float shift = (mod(row, 2) == 1) ? 0.5 : 0;
    float col = floor(x - shift + 0.5);
    cx = col + shift;
    cy = row * h;
    float best = distance(point(x, y, 0), point(cx, cy, 0));
    /* The two neighbours in the rows above and below may be nearer. */
    float dr, dc;
    for (dr = -1; dr <= 1; dr += 2) {
        float r2 = row + dr;
        float sh2 = (mod(r2, 2) == 1) ? 0.5 : 0;
        for (dc = -1; dc <= 0; dc += 1) {
            float c2 = floor(x - sh2) + dc + 1;
            float d = distance(point(x, y, 0), point(c2 + sh2, r2 * h, 0));
            if (d < best) {
                best = d;
                cx = c2 + sh2;
                cy = r2 * h;
            }
        }
    }
    return best;
}

#endif /* PATTERNS_H */
