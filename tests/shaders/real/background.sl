/*
 * background: an imager that puts a vertical gradient behind the image, composited under
 * the rendered colour by its alpha, with an optional checkerboard to show transparency.
 */
//! test run
//! vars: Ci,alpha
imager background(
    color top = color(0.3, 0.45, 0.8), bottom = color(0.9, 0.85, 0.7);
    float checks = 0, checksize = 16)
{
    float y = v;
    color bg = mix(top, bottom, smoothstep(0, 1, y));
    if (checks != 0) {
        float cx = floor(xcomp(P) / checksize), cy = floor(ycomp(P) / checksize);
        if (mod(cx + cy, 2) == 1)
            bg *= 0.8;
    }
    Ci = Ci + (1 - alpha) * bg;
    alpha = 1;
}
