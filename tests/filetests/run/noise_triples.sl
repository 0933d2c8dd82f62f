// Three independent noise(P) calls close together run as one noise3.f.ppp call, the later
// two's arguments computed ahead; a call whose argument needs the result of the one it would
// join starts a group of its own, and two left over make a pair. Every backend must give the
// interpreter's bits.
//! test run
surface triples() {
    point p = P * 4;
    float a = noise(p);
    point q = p * 2 + vector(0.25, 0, 0);
    float b = noise(q);
    float c = noise(q * 2 - p);
    float d = noise(p * 3 + c);
    float e = noise(p * 5 + d);
    float f = noise(p * 7 - 0.5);
    Ci = color(a + b * 0.5 + c * 0.25, d - e, f);
}
