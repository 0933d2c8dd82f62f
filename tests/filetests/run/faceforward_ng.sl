// faceforward(N, I) orients N against I by the geometric normal Ng (RI Spec 3.1: Nref = Ng),
// not by N itself. On the grid Ng = (0, 0, -1) faces the eye and I·Ng < 0, so n = (0, 0, 1)
// comes back unchanged; with Nref = n it would have been flipped.
//! test run
//! at: 0,0 Ci = 0, 0, 1
//! at: 12,6 Ci = 0, 0, 1
surface faceforward_ng() {
    normal n = normal(0, 0, 1);
    Ci = color faceforward(n, I);
}
