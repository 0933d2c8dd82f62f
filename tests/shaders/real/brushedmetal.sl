/*
 * brushedmetal: anisotropic specular after Ward's elliptical Gaussian, with the brushing
 * direction along dPdu rotated by an angle, two roughnesses across and along the grain,
 * and fine brushing streaks from stretched noise modulating the reflectance.
 */
//! test run
//! args: -I include
//! light: lamp
#include "notes.h"

color ward(normal Nn; vector V, X, Y; float xrough, yrough)
{
    color C = 0;
    float nv = max(Nn . V, 1e-4);
    illuminance(P, Nn, PI / 2) {
        vector Ln = normalize(L);
        float nl = Nn . Ln;
        vector H = normalize(V + Ln);
        float hx = (H . X) / xrough, hy = (H . Y) / yrough, nh = max(H . Nn, 1e-4);
        float rho = exp(-2 * (hx * hx + hy * hy) / (1 + nh)) /
                    (4 * PI * xrough * yrough * sqrt(max(nl * nv, 1e-8)));
        C += Cl * nl * rho;
    }
    return C;
}

surface brushedmetal(
    float Ka = 0.05, Kd = 0.1, Ks = 0.9, xroughness = 0.3, yroughness = 0.05;
    float angle = 30, streakfreq = 300, streakamount = 0.3;
    color metalcolor = color(0.8, 0.82, 0.85))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    vector along = normalize(dPdu);
    vector across = normalize(Nf ^ along);
    float a = radians(angle);
    vector X = along * cos(a) + across * sin(a);
    vector Y = normalize(Nf ^ X);
    float ss, tt;
    rotate2d(s, t, a, 0.5, 0.5, ss, tt);
    float streak = 1 - streakamount * noise(point(ss * 2, tt * streakfreq, 0));
    Oi = Os;
    Ci = Os * metalcolor * (Ka * ambient() + Kd * diffuse(Nf) +
                            Ks * streak * ward(Nf, V, X, Y, xroughness, yroughness));
}

light lamp(float intensity = 2; point from = point(0.3, 0.5, -1))
{
    illuminate(from)
        Cl = intensity / (L . L);
}
