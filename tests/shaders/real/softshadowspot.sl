/*
 * softshadowspot: the classic spotlight (a cone with a smooth edge and a beam distribution
 * exponent) with a shadow map lookup through four corner points for a soft edge, and a
 * light category so surfaces can pick it. Lights a card.
 */
//! test run
//! light: softshadowspot
light softshadowspot(float intensity = 1; color lightcolor = 1;
                     point from = point(0, 0.5, -1), to = point(0, 0, 1);
                     float coneangle = radians(35), conedeltaangle = radians(8),
                     beamdistribution = 2;
                     string shadowname = "", __category = "key";
                     float samples = 16, width = 1, blur = 0, bias = 0.02, shadowsize = 0.05)
{
    uniform vector A = (to - from) / length(to - from);
    uniform float cosoutside = cos(coneangle), cosinside = cos(coneangle - conedeltaangle);
    illuminate(from, A, coneangle) {
        float cosangle = L . A / length(L);
        float atten = pow(cosangle, beamdistribution) / (L . L);
        atten *= smoothstep(cosoutside, cosinside, cosangle);
        if (shadowname != "") {
            vector du2 = shadowsize * normalize(A ^ vector(0, 1, 0));
            vector dv2 = shadowsize * normalize(A ^ du2);
            atten *= 1 - shadow(shadowname, Ps - du2 - dv2, Ps + du2 - dv2, Ps - du2 + dv2,
                                Ps + du2 + dv2, "samples", samples, "width", width,
                                "blur", blur, "bias", bias);
        }
        Cl = atten * intensity * lightcolor;
    }
}

surface card(float Kd = 1)
{
    Ci = Cs * Kd * diffuse(faceforward(normalize(N), I));
}
