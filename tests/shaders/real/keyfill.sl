/*
 * keyfill: a surface that treats its lights by category: "key" lights give a sharp
 * highlight and wrapped diffuse, "fill" lights only soft diffuse, and the rest nothing.
 * The shading pieces are nested functions that read the shader's normal and view vector
 * through extern.
 */
//! test run
//! light: keylight
//! light: filllight
surface keyfill(
    float Kkey = 1, Kfill = 0.4, Ks = 0.5, roughness = 0.08, wrap = 0.2;
    color basecolor = color(0.7, 0.6, 0.5))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);

    color keyterm()
    {
        extern normal Nf;
        extern vector V;
        extern float wrap, roughness, Ks;
        color c = 0;
        illuminance("key", P, Nf, PI) {
            vector Ln = normalize(L);
            c += Cl * (max(0, (Ln . Nf + wrap) / (1 + wrap)) +
                       Ks * pow(max(0, normalize(Ln + V) . Nf), 1 / roughness));
        }
        return c;
    }

    color fillterm()
    {
        extern normal Nf;
        color c = 0;
        illuminance("fill", P, Nf, PI / 2)
            c += Cl * (normalize(L) . Nf);
        return c;
    }

    Oi = Os;
    Ci = Os * basecolor * (Kkey * keyterm() + Kfill * fillterm());
}

light keylight(float intensity = 1; point from = point(-1, 1, -1); string __category = "key")
{
    illuminate(from)
        Cl = intensity;
}

light filllight(float intensity = 0.5; point from = point(1, 0, -1); string __category = "fill")
{
    illuminate(from)
        Cl = intensity;
}
