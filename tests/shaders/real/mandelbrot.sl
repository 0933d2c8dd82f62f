/*
 * mandelbrot: the Mandelbrot set on (s, t), the classic demonstration shader: a while loop
 * whose exit varies from point to point, a smooth iteration count from the escape radius,
 * and a colour from a spline over it.
 */
//! test run
// At the centre (6, 3), c = -0.6 + 0i lies in the main cardioid: never escapes, so inside.
//! at: 6,3 Ci = 0, 0, 0
surface mandelbrot(float maxiter = 40, centerx = -0.6, centery = 0, scale = 2.5;
                   color inside = 0)
{
    float cr = centerx + (s - 0.5) * scale, ci = centery + (t - 0.5) * scale;
    float zr = 0, zi = 0, n = 0;
    while (n < maxiter && zr * zr + zi * zi < 256) {
        float tmp = zr * zr - zi * zi + cr;
        zi = 2 * zr * zi + ci;
        zr = tmp;
        n += 1;
    }
    if (n >= maxiter)
        Ci = inside;
    else {
        /* The fractional escape count: log2 of log of |z|. */
        float mu = n + 1 - log(log(sqrt(zr * zr + zi * zi)), 2);
        float x = mod(mu / 16, 1);
        Ci = color spline(x, color(0, 0, 0.2), color(0, 0, 0.2), color(0.1, 0.4, 0.9),
                          color(1, 1, 1), color(1, 0.7, 0), color(0.4, 0, 0), color(0, 0, 0.2),
                          color(0, 0, 0.2));
    }
    Oi = 1;
}
