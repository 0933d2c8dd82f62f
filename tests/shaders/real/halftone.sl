/*
 * halftone: a printed look: the shaded colour is split into cyan, magenta, yellow and black
 * inks, and each ink is printed as dots on its own screen, rotated to the printers'
 * classic angles (15, 75, 0 and 45 degrees), a dot's area proportional to the ink.
 */
//! test run
//! light: lamp
#define rotate2d(x, y, rad, ox, oy, rx, ry) \
    rx = ((x) - (ox)) * cos(rad) - ((y) - (oy)) * sin(rad) + (ox); \
    ry = ((x) - (ox)) * sin(rad) + ((y) - (oy)) * cos(rad) + (oy)

/* Coverage of a dot screen of the given frequency and angle for ink amount `ink`. */
float screendot(float x, y, freq, angle, ink)
{
    float rx, ry;
    rotate2d(x, y, radians(angle), 0, 0, rx, ry);
    float cx = mod(rx * freq, 1) - 0.5, cy = mod(ry * freq, 1) - 0.5;
    /* A dot of area `ink` in the unit cell has radius sqrt(ink / PI). */
    float r = sqrt(max(ink, 0) / PI);
    return 1 - smoothstep(r - 0.05, r + 0.05, sqrt(cx * cx + cy * cy));
}

surface halftone(float Ka = 0.2, Kd = 0.8, freq = 12; color basecolor = color(0.9, 0.4, 0.2))
{
    normal Nf = faceforward(normalize(N), I);
    color shaded = basecolor * (Ka * ambient() + Kd * diffuse(Nf));
    /* Under-colour removal: black takes what the three inks share. */
    float c = 1 - comp(shaded, 0), m = 1 - comp(shaded, 1), y = 1 - comp(shaded, 2);
    float k = min(c, m, y);
    c -= k; m -= k; y -= k;
    float dc = screendot(s, t, freq, 15, c), dm = screendot(s, t, freq, 75, m);
    float dy = screendot(s, t, freq, 0, y), dk = screendot(s, t, freq, 45, k);
    /* Inks subtract from white paper. */
    color paper = 1;
    paper *= 1 - dc * color(1, 0, 0);
    paper *= 1 - dm * color(0, 1, 0);
    paper *= 1 - dy * color(0, 0, 1);
    Ci = paper * (1 - dk);
}

light lamp(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
