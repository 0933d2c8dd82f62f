// Straight-line arithmetic on every lane, tails included: each backend agrees bit for bit.
// At (12,6): s = 12.5/13, t = 6.5/7, so (s·t)(s + t)/(1 + s) = 0.860344 by hand.
//! test run
//! grid: 13x7
//! vars: Ci,Oi
//! at: 0,0 Ci = 0.0192307699, 0.0357142873, 0.5
//! at: 12,6 Oi = 0.860344052, 0.860344052, 0.860344052 tol 1e-6
surface arith_tails(float k = 0.5) {
    Ci = color(s * 0.5, t * 0.5, k);
    Oi = (s * t) * (s + t) / (1 + s);
}
