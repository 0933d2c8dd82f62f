// ++ and -- (3Delight and PRMan 13 syntax): prefix and statement forms add or subtract 1,
// a postfix used as a value yields the old value. At every point: i counts 0..4 with i++
// (5 iterations), then j = i++ takes 5 and leaves i = 6, --i gives 5, a[1]-- leaves 1.
// So Ci = (j, i, a[1]) = (5, 5, 1) everywhere; p++ adds 1 to each component of a point,
// so Oi = (1, 2, 3).
//! test run
//! grid: 5x3
//! at: 0,0 Ci = 5, 5, 1
//! at: 4,2 Ci = 5, 5, 1
//! at: 2,1 Oi = 1, 2, 3
//! vars: Ci,Oi
surface increment_ops() {
    float i = 0, n = 0;
    for (i = 0; i < 5; i++)
        n++;
    float j = i++;
    --i;
    float a[2] = {0, 2};
    a[1]--;
    point p = point(0, 1, 2);
    p++;
    Ci = color(j, i, a[1]) + 0 * n;
    Oi = color(xcomp(p), ycomp(p), zcomp(p));
}
