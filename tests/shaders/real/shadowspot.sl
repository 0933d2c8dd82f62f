/*
 * shadowspot: a spotlight with a smooth penumbra, a cos^n beam distribution, inverse-square
 * falloff that can be switched off, and a depth-map shadow when a map is named (the
 * blur, samples and bias parameters of shadow()).
 */
//! test run
//! light: shadowspot from=0,0,0 to=0,0,1
/* A matte card to show the light on (the first shader of the file is the one run). */
surface shadowspot_card(float Kd = 1)
{
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * Cs * Kd * diffuse(Nf);
}

light shadowspot(
    float intensity = 1; color lightcolor = 1;
    point from = point "shader" (0, 0, -1), to = point "shader" (0, 0, 0);
    float coneangle = radians(40), conedeltaangle = radians(5), beamdistribution = 2;
    float decay = 2;
    string shadowname = ""; float samples = 16, blur = 0.01, bias = 0.01)
{
    uniform vector A = normalize(to - from);
    uniform float cosoutside = cos(coneangle), cosinside = cos(coneangle - conedeltaangle);
    illuminate(from, A, coneangle) {
        float dist = length(L);
        float cosangle = (L . A) / dist;
        float atten = pow(cosangle, beamdistribution) / pow(max(dist, 1e-4), decay);
        atten *= smoothstep(cosoutside, cosinside, cosangle);
        if (shadowname != "")
            atten *= 1 - shadow(shadowname, Ps, "samples", samples, "blur", blur, "bias", bias);
        Cl = atten * intensity * lightcolor;
    }
}
