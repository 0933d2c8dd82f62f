/*
 * sunsky: daylight as two lights: a sun (solar with a small cone, a colour from its
 * elevation) and a sky, an ambient light whose colour blends from horizon to zenith with
 * the surface normal's height. The card reads both, the sky through ambient().
 */
//! test run
//! light: sun
//! light: sky
light sun(float intensity = 1; vector sundir = vector(0.4, 0.6, -0.7); float angle = 0.02)
{
    uniform float elevation = ycomp(normalize(sundir));
    /* Low sun is redder: the path through the air is longer. */
    uniform color suncolor = mix(color(1, 0.45, 0.2), color(1, 0.97, 0.9),
                                 smoothstep(0, 0.5, elevation));
    solar(-sundir, angle) {
        Cl = intensity * suncolor;
    }
}

light sky(float intensity = 0.4; color zenith = color(0.25, 0.45, 0.9),
          horizon = color(0.75, 0.85, 1))
{
    normal Nn = normalize(N);
    float up = clamp(ycomp(Nn) * 0.5 + 0.5, 0, 1);
    Cl = intensity * mix(horizon, zenith, up);
}

surface card(float Ka = 1, Kd = 0.8)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = Cs * (Ka * ambient() + Kd * diffuse(Nf));
}
