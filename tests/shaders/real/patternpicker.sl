/*
 * patternpicker: one shader, several patterns, chosen by a string parameter compared
 * with == (as studio shaders did before shader networks); an unknown name falls back to a
 * flat colour and says so once with printf. The pattern's name is also matched against a
 * regular expression to pick a filtered or an unfiltered variant.
 */
//! test run
//! light: lamp
//! set: pattern=stripes_aa
#define PULSE(a, b, x) (step((a), (x)) - step((b), (x)))

surface patternpicker(string pattern = "checks"; float freq = 5;
                      color c1 = color(1, 0.9, 0.2), c2 = color(0.1, 0.3, 0.6); float Kd = 1)
{
    float ss = s * freq, tt = t * freq, f = 0;
    uniform float filtered = match("_aa$", pattern);
    string base = pattern;
    if (filtered != 0)
        base = (match("^stripes", pattern) != 0) ? "stripes" : "checks";
    if (base == "checks")
        f = mod(floor(ss) + floor(tt), 2);
    else if (base == "stripes") {
        if (filtered != 0) {
            float w = abs(Du(ss) * du) + abs(Dv(ss) * dv);
            f = filterstep(0.5, mod(ss, 1), mod(ss, 1) + w, "filter", "box");
        } else
            f = PULSE(0.5, 1, mod(ss, 1));
    } else if (base == "dots")
        f = 1 - step(0.3, distance(point(mod(ss, 1), mod(tt, 1), 0), point(0.5, 0.5, 0)));
    else {
        printf("patternpicker: unknown pattern \"%s\"\n", pattern);
        f = 0.5;
    }
    normal Nf = faceforward(normalize(N), I);
    Ci = mix(c1, c2, f) * Kd * diffuse(Nf);
}

light lamp(float intensity = 1; point from = point(0, 0, -1))
{
    illuminate(from)
        Cl = intensity;
}
