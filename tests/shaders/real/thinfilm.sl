/*
 * thinfilm: a soap bubble's iridescence: the film's thickness varies with noise and runs
 * thinner at the top; the colour of the interference is a spline over the optical path
 * difference (a rough, hand-picked table of interference colours), strongest at
 * grazing angles by Fresnel, over an almost transparent body.
 */
//! test run
//! vars: Ci,Oi
//! light: lamp
surface thinfilm(float Ks = 0.8, roughness = 0.02, thickness = 1, swirl = 0.3, eta = 1.33;
                 float opacity = 0.15)
{
    color interference[9] = { color(0.1, 0.1, 0.1), color(0.1, 0.1, 0.1), color(0.9, 0.8, 0.5),
                              color(0.8, 0.3, 0.6), color(0.2, 0.3, 0.9), color(0.3, 0.9, 0.5),
                              color(0.9, 0.9, 0.3), color(0.9, 0.4, 0.5), color(0.9, 0.4, 0.5) };
    normal Nf = faceforward(normalize(N), I);
    vector In = normalize(I);
    float kr, kt;
    fresnel(In, Nf, 1 / eta, kr, kt);
    float d = thickness * (1 - 0.5 * t) * (1 + swirl * (2 * noise(P * 3) - 1));
    /* The path difference inside the film grows as the light runs through it at a slant. */
    float cosr = sqrt(max(0, 1 - (1 - (Nf . -In) * (Nf . -In)) / (eta * eta)));
    float opd = mod(2 * eta * d * cosr, 1);
    color film = spline(opd, interference);
    Oi = opacity + kr;
    Ci = film * (kr + 0.2) * (0.5 + Ks * specular(Nf, -In, roughness));
}

light lamp(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
