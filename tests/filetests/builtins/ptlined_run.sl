// ptlined on every backend, lane by lane: points before the segment's start (t <= 0), past
// its end (t >= 1) and beside it, a segment that is a point (p0 == p1) on some lanes only,
// and one so long that t is inf / inf = NaN (the reference's tests send NaN to p0).
//! test run
//! vars: Ci,Oi
// At (6, 3) P = (0, 0, 1): on the first segment; before (0.5, 0, 1), the start of the second.
//! at: 6,3 Ci = 0, 0.5, 0 tol 1e-6
// At (0, 3) P.x = 2/26 - 1: 0.5 - 1/13 from a, and 1 - 1/26 from (1/26, 0, 1).
//! at: 0,3 Ci = 0.4230769, 0.9615385, 0 tol 1e-6
surface ptlined_run() {
    point a = point(-0.5, 0, 1), b = point(0.5, 0, 1);
    float along = ptlined(a, b, P);
    float point_like = ptlined(point(u, 0, 1), point(s > 0.5 ? u : u + v, 0, 1), P);
    float slanted = ptlined(point(0, -1, 0.5), point(xcomp(P), 1, 2), P * 1.5);
    float nan = ptlined(point(3e38, 0, 0), b, P);
    Ci = color(along, point_like, 0);
    Oi = color(slanted, nan, ptlined(b, a, P));
}
