// color "hsv" (h, s, v) and ctransform to rgb on every backend, lane by lane: hues across
// all six sectors and past [0, 1) both ways (they wrap), the edge h = 1 - ulp, grey (s = 0),
// an infinite hue (treated as 0), and the identity casts from rgb.
//! test run
//! vars: Ci,Oi
// At (0, 0) h = 7 / 26 - 2 wraps to 7 / 26, sector 1 with f = 6 h - 1 = 8 / 13 (s = 0.75, v = 1):
// (q, v, p) = (1 - 0.75 f, 1, 0.25).
//! at: 0,0 Ci = 0.5384615, 1, 0.25 tol 1e-6
surface hsv_cast_run() {
    float h = u * 7 - 2;
    color a = color "hsv" (h, 0.75, 1);
    color b = ctransform("hsv", "rgb", color(s > 0.5 ? 0.99999994 : -1e-9, t, u));
    color grey = color "hsv" (h, 0, v);
    color far = ctransform("hsv", "rgb", color(1e30 * (1 + 1e30 * (u - 0.5)), 1, 1));
    color same = color "rgb" (u, v, h) + ctransform("rgb", a) + ctransform("rgb", "rgb", b);
    Ci = a;
    Oi = b + grey * 3 + far * 5 + same * 7;
}
