/*
 * gooch: Gooch, Gooch, Shirley and Cohen's cool-to-warm technical illustration shading
 * (SIGGRAPH 1998): the light's cosine blends from a cool blue to a warm yellow, each mixed
 * with the object's colour, plus a highlight and a dark outline. Which term dominates is
 * a string parameter.
 */
//! test run
//! light: lamp
//! light: lamp from=1,-1,-1 intensity=0.4
surface gooch(float b = 0.4, y = 0.4, alpha = 0.2, beta = 0.6, Ks = 0.6, roughness = 0.1;
              string style = "gooch"; color surfcolor = color(0.8, 0.3, 0.2))
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color kcool = color(0, 0, b) + alpha * surfcolor;
    color kwarm = color(y, y, 0) + beta * surfcolor;
    color C = 0;
    float nlights = 0;
    illuminance(P, Nf, PI) {
        float t = (1 + normalize(L) . Nf) / 2;
        C += mix(kcool, kwarm, t);
        nlights += 1;
    }
    if (nlights > 0)
        C /= nlights;
    else
        C = kcool;
    if (style == "gooch")
        C += Ks * specular(Nf, V, roughness);
    else if (style == "flat")
        C = surfcolor;
    float outline = 1 - smoothstep(0.1, 0.25, Nf . V);
    Ci = mix(C, color 0, outline);
}

light lamp(float intensity = 1; point from = point(-1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
