/*
 * starfield: a night sky for a backdrop: one star in some cells of a grid over the view
 * direction, with a random brightness and temperature colour, a faint glow around it, and
 * a nebula of fBm. Prints the settings once, as shader writers do while tuning.
 */
//! test run
surface starfield(float density = 0.3, frequency = 40, glowsize = 0.15;
                  float nebula = 0.3, verbose = 0; string label = "stars")
{
    vector D = normalize(I);
    float ss = atan(xcomp(D), zcomp(D)) * frequency, tt = asin(ycomp(D)) * frequency;
    float cs = floor(ss), ct = floor(tt);
    point cell = point(cs, ct, 0);
    float hasstar = step(1 - density, float cellnoise(cell));
    point starpos = cell + point(0.5, 0.5, 0) + 0.6 * (vector cellnoise(cell + vector(3, 1, 0)) - 0.5);
    float d = distance(point(ss, tt, 0), point(xcomp(starpos), ycomp(starpos), 0));
    float bright = hasstar * pow(float cellnoise(cell + vector(9, 9, 0)), 2);
    float star = bright * (1 - smoothstep(0, glowsize, d));
    /* Hot stars are blue, cool ones red. */
    float temp = float cellnoise(cell + vector(5, 2, 7));
    color starcolor = mix(color(1, 0.6, 0.4), color(0.7, 0.8, 1), temp);
    float neb = 0, amp = 0.5, f = 2;
    uniform float i;
    for (i = 0; i < 3; i += 1) {
        neb += amp * (2 * noise(D * f) - 1);
        amp *= 0.5;
        f *= 2;
    }
    neb = nebula * max(0, neb);
    if (verbose != 0)
        printf("%s: density %g frequency %g\n", label, density, frequency);
    Oi = 1;
    Ci = star * starcolor + neb * color(0.3, 0.1, 0.4);
}
