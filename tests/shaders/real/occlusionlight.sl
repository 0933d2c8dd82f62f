/*
 * occlusionlight: an environment light in the style of the ambient-occlusion lights:
 * without a `solar` or `illuminate` it is an ambient light, and its Cl is the sky colour
 * scaled by the unoccluded fraction from occlusion() and tinted by indirectdiffuse() when
 * asked. It lights a matte card here.
 */
//! test run
//! light: occlusionlight
surface occlusionlight_card(float Kd = 1)
{
    Oi = Os;
    Ci = Os * Cs * Kd * ambient();
}

light occlusionlight(
    float intensity = 1, samples = 16, maxdist = 10, indirect = 0;
    color skycolor = color(0.7, 0.8, 1);
    string envmap = "", __category = "environment")
{
    normal Ns = normalize(N);
    float hits = occlusion(Ps, Ns, samples, "maxdist", maxdist);
    color sky = skycolor;
    if (envmap != "")
        sky = color environment(envmap, vector Ns);
    color bounce = 0;
    if (indirect > 0)
        bounce = indirectdiffuse(Ps, Ns, samples);
    Cl = intensity * ((1 - hits) * sky + indirect * bounce);
}
