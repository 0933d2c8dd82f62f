/*
 * superlight: a spotlight with the controls of the big production lights: a superellipse
 * cross-section for the cone (width, height, roundness, edge softness), near and far
 * falloff ramps, a distance falloff with an exponent, a noisy cookie, a shadow map with
 * its blur, bias and samples, a colour for shadowed areas, and the __nondiffuse and
 * __nonspecular flags passed on to surfaces. Lights a card that uses them.
 */
//! test run
//! light: superlight
//! light: superlight from=1,1,-1 to=0,0,1 nonspecular=1 lightcolor=0.2,0.4,1 roundness=0.2

/* How far (x, y) is out along a superellipse of half-widths a, b: 1 on its edge. */
float superellipse_radius(float x, y, a, b, roundness)
{
    if (roundness < 1e-4)
        return max(abs(x) / a, abs(y) / b);
    float r = 2 / roundness;
    return pow(pow(abs(x) / a, r) + pow(abs(y) / b, r), 1 / r);
}

/* 1 inside the inner superellipse (a, b), 0 outside the outer one (A, B), a smooth ramp
 * between them by where (x, y) sits between the two edges. */
float superellipse(float x, y, a, b, A, B, roundness)
{
    float inner = superellipse_radius(x, y, a, b, roundness);
    float outer = superellipse_radius(x, y, A, B, roundness);
    if (inner <= 1)
        return 1;
    if (outer >= 1)
        return 0;
    return smoothstep(0, 1, (1 - outer) / ((1 - outer) + (inner - 1)));
}

light superlight(
    float intensity = 1; color lightcolor = 1;
    point from = point(0, 0, -2), to = point(0, 0, 0);
    float width = 0.5, height = 0.4, wedge = 0.1, hedge = 0.1, roundness = 1;
    float nearedge = 0.5, nearstart = 0.2, faredge = 5, farend = 10;
    float falloff = 2, falloffdist = 1, maxintensity = 4;
    float noiseamp = 0.3, noisefreq = 4; vector noiseoffset = vector(0, 0, 0);
    string shadowname = ""; float shadowblur = 0.01, shadowbias = 0.01, shadowsamples = 16;
    color shadowcolor = 0;
    float nondiffuse = 0, nonspecular = 0;
    output varying float __nondiffuse = 0, __nonspecular = 0)
{
    vector axis = normalize(to - from);
    /* A frame for the cone's cross-section: up is world y unless the light looks along it. */
    vector up = abs(axis . vector(0, 1, 0)) > 0.99 ? vector(1, 0, 0) : vector(0, 1, 0);
    vector xdir = normalize(up ^ axis), ydir = axis ^ xdir;
    __nondiffuse = nondiffuse;
    __nonspecular = nonspecular;
    illuminate(from, axis, PI / 2) {
        vector Lf = L;
        float z = Lf . axis;
        float x = (Lf . xdir) / z, y = (Lf . ydir) / z;
        float atten = superellipse(x, y, width, height, width + wedge, height + hedge, roundness);
        /* Near and far ramps along the axis, and the distance falloff clamped near the light. */
        atten *= smoothstep(nearstart, nearedge, z) * (1 - smoothstep(faredge, farend, z));
        float d = length(Lf);
        if (falloff != 0) {
            if (d <= falloffdist)
                atten *= mix(maxintensity, 1, pow(d / falloffdist, falloff));
            else
                atten *= pow(falloffdist / d, falloff);
        }
        /* Cookie: noise over the cross-section. */
        atten *= 1 - noiseamp + noiseamp * noise(point(x, y, 0) * noisefreq + noiseoffset);
        color lcol = lightcolor;
        if (shadowname != "") {
            float unoccluded = 1 - shadow(shadowname, Ps, "blur", shadowblur, "bias", shadowbias,
                                          "samples", shadowsamples);
            lcol = mix(shadowcolor, lcol, unoccluded);
        }
        Cl = intensity * atten * lcol;
    }
}

surface card(float Kd = 0.8, Ks = 0.5, roughness = 0.2)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = Cs * (Kd * diffuse(Nf) + Ks * specular(Nf, -normalize(I), roughness));
}
