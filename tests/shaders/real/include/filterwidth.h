/*
 * filterwidth.h: filter-width estimates and box-filtered pattern primitives in the manner
 * of the antialiasing headers that collected shaders include, written for these tests.
 * Each filtered function is the box-filtered version of its sharp primitive: the integral
 * of the primitive over [x - w/2, x + w/2], divided by w.
 */
#ifndef FILTERWIDTH_H
#define FILTERWIDTH_H 1

#define MINFILTWIDTH 1.0e-6

/* How much x changes from one shading sample to the next. */
#define filterwidth(x) max(abs(Du(x) * du) + abs(Dv(x) * dv), MINFILTWIDTH)
/* The same for a point: the side of the micropolygon's area. */
#define filterwidthp(p) max(sqrt(area(p)), MINFILTWIDTH)

/* Fade a pattern g toward its average once its features get smaller than the filter. */
#define fadeout(g, g_avg, featuresize, fwidth) \
    mix((g), (g_avg), smoothstep(0.2, 0.6, (fwidth) / (featuresize)))

#define boxstep(a, b, x) clamp(((x) - (a)) / ((b) - (a)), 0, 1)

/* step(edge, x) box-filtered over width w. */
float filteredstep(float edge, x, w)
{
    return clamp((x + w / 2 - edge) / w, 0, 1);
}

/* pulse(edge0, edge1, x) box-filtered over width dx: the overlap of the filter's interval
 * with [edge0, edge1], as a fraction of its width. */
float filteredpulse(float edge0, edge1, x, dx)
{
    float x0 = x - dx / 2;
    float x1 = x0 + dx;
    return max(0, (min(x1, edge1) - max(x0, edge0)) / dx);
}

/* A train of pulses of the given period, on for `width` at the start of each period,
 * box-filtered. The integral of the train from 0 to x is floor(x/p)*w + min(mod(x,p), w). */
float filteredpulsetrain(float width, period, x, dx)
{
    float w = width / period;
    float x0 = x / period - dx / (2 * period), x1 = x0 + dx / period;
    float fx0 = x0 - floor(x0), fx1 = x1 - floor(x1);
    float i0 = floor(x0) * w + min(fx0, w);
    float i1 = floor(x1) * w + min(fx1, w);
    return (i1 - i0) * period / dx;
}

/* abs(x) box-filtered: the integral of |x| is x|x|/2. */
float filteredabs(float x, dx)
{
    float x0 = x - dx / 2, x1 = x + dx / 2;
    return (sign(x1) * x1 * x1 - sign(x0) * x0 * x0) / (2 * dx);
}

#endif /* FILTERWIDTH_H */
