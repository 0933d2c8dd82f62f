/*
 * messenger: a surface that asks the other shaders of its group about themselves: the
 * displacement's amplitude (to darken deep grooves), the atmosphere's density (to pre-fade
 * its colour) and, per light, whether it is a fill light through lightsource(). Every
 * query has a default for when the other shader or parameter is absent, as here.
 */
//! test run
//! vars: Ci,Oi
//! light: fill
//! light: fill isfill=0 from=1,1,-1
surface messenger(float Ka = 0.3, Kd = 0.8, fillscale = 0.5; color basecolor = color(0.6, 0.7, 0.5))
{
    float amp = 0;
    float hasdisp = displacement("Km", amp);
    float dens = 0;
    if (atmosphere("density", dens) == 0)
        dens = 0.05;
    string dispname = "";
    displacement("name", dispname);
    normal Nf = faceforward(normalize(N), I);
    color C = 0;
    illuminance(P, Nf, PI / 2) {
        float isfill = 0;
        if (lightsource("isfill", isfill) == 0)
            isfill = 0;
        C += Cl * (normalize(L) . Nf) * (isfill != 0 ? fillscale : 1);
    }
    float groove = hasdisp * clamp(amp * 10, 0, 1);
    Oi = Os;
    Ci = Os * basecolor * (Ka * ambient() + Kd * C) * (1 - 0.5 * groove) * (1 - dens);
    if (dispname == "threads")
        Ci *= 0.9;
}

light fill(float intensity = 1, isfill = 1; point from = point(-1, 0, -1))
{
    illuminate(from)
        Cl = intensity;
}
