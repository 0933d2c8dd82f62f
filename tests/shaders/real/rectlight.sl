/*
 * rectlight: an area-ish rectangle light made of a grid of point emitters, each one an
 * illuminate with a cosine cone toward the front of the rectangle, so a surface sees
 * several lights whose sum softens the highlight; plus a card to light.
 */
//! test run
//! light: rectlight
light rectlight(float intensity = 0.6; color lightcolor = color(1, 0.9, 0.8);
                point center = point(0, 0.5, -1); vector xaxis = vector(0.5, 0, 0),
                yaxis = vector(0, 0.3, 0.1); float nu = 3, nv = 2)
{
    vector facing = normalize(xaxis ^ yaxis);
    float i, j;
    for (i = 0; i < nu; i += 1) {
        for (j = 0; j < nv; j += 1) {
            point Pl = center + ((i + 0.5) / nu - 0.5) * xaxis + ((j + 0.5) / nv - 0.5) * yaxis;
            illuminate(Pl, facing, PI / 2) {
                float cosine = normalize(L) . facing;
                Cl = intensity * lightcolor * cosine / (nu * nv * max(L . L, 0.01));
            }
        }
    }
}

surface card(float Kd = 1, Ks = 0.6, roughness = 0.05)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = Cs * Kd * diffuse(Nf) + Ks * specular(Nf, -normalize(I), roughness);
}
