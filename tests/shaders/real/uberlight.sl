/*
 * uberlight: a studio light after the many-parameter lights of the production notes: a
 * superellipse cross-section (width, height, roundness, with edge softness), near and far
 * cut-on/cut-off distances with their own soft edges, a distance falloff that starts at a
 * given distance, a noise "cookie" over the beam, barn doors in the light's x and y, and an
 * optional shadow map with a density and colour.
 */
//! test run
//! light: uberlight

/* A matte card to show the light on (the first shader of the file is the one run). */
surface uberlight_card(float Kd = 1)
{
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * Cs * Kd * diffuse(Nf);
}

/* 0 outside, 1 inside the superellipse |x/a|^(2/r) + |y/b|^(2/r) = 1, soft over `edge`. */
float superellipse(float x, y, a, b, roundness, edge)
{
    float r = max(roundness, 0.01);
    float d = pow(pow(abs(x / a), 2 / r) + pow(abs(y / b), 2 / r), r / 2);
    return 1 - smoothstep(1 - edge, 1 + edge, d);
}

light uberlight(
    float intensity = 1; color lightcolor = 1;
    float width = 0.6, height = 0.4, roundness = 0.8, edgewidth = 0.1;
    float cuton = 0.01, cutoff = 100, nearedge = 0.05, faredge = 5;
    float falloff = 0, falloffdist = 1, maxintensity = 10;
    float noiseamp = 0.3, noisefreq = 4; vector noiseoffset = 0;
    float barnleft = -1, barnright = 1, barntop = 1, barnbottom = -1, barnedge = 0.05;
    string shadowmap = ""; float shadowblur = 0.01, shadowbias = 0.02, shadowdensity = 1;
    color shadowcolor = 0;
    string lightspace = "shader")
{
    uniform point from = point "shader" (0, 0, 0);
    uniform vector axis = normalize(vector "shader" (0, 0, 1));
    illuminate(from, axis, PI / 2) {
        point Pl = transform(lightspace, Ps);
        float z = zcomp(Pl);
        float x = xcomp(Pl) / max(z, 1e-4), y = ycomp(Pl) / max(z, 1e-4);
        float atten = superellipse(x, y, width, height, roundness, edgewidth);
        atten *= smoothstep(cuton - nearedge, cuton, z) *
                 (1 - smoothstep(cutoff, cutoff + faredge, z));
        if (falloff > 0) {
            float d = length(L);
            atten *= d < falloffdist ? 1 : min(maxintensity, pow(falloffdist / d, falloff));
        }
        atten *= 1 + noiseamp * (2 * noise(point(x, y, 0) * noisefreq + noiseoffset) - 1);
        atten *= smoothstep(barnleft - barnedge, barnleft + barnedge, x) *
                 (1 - smoothstep(barnright - barnedge, barnright + barnedge, x)) *
                 smoothstep(barnbottom - barnedge, barnbottom + barnedge, y) *
                 (1 - smoothstep(barntop - barnedge, barntop + barnedge, y));
        color lit = intensity * lightcolor;
        if (shadowmap != "") {
            float sh = shadowdensity * shadow(shadowmap, Ps, "blur", shadowblur, "bias", shadowbias);
            lit = mix(lit, shadowcolor, sh);
        }
        Cl = max(atten, 0) * lit;
    }
}
