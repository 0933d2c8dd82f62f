/*
 * material.h: reusable reflectance models, written as functions the way the classic
 * material headers are (with helper functions nested inside them reaching the caller's
 * variables through extern), and written for these tests.
 */
#ifndef MATERIAL_H
#define MATERIAL_H 1

/* Plastic: diffuse plus a white-ish highlight. */
color MaterialPlastic(normal Nf; color basecolor; float Ka, Kd, Ks, roughness)
{
    extern vector I;
    return basecolor * (Ka * ambient() + Kd * diffuse(Nf))
         + Ks * specular(Nf, -normalize(I), roughness);
}

/* Oren-Nayar rough diffuse (the qualitative model, its published A and B terms). */
color MaterialClay(normal Nf; color basecolor; float Ka, Kd, roughness)
{
    extern point P;
    extern vector I;
    vector V = -normalize(I);
    float sigma2 = roughness * roughness;
    float A = 1 - 0.5 * sigma2 / (sigma2 + 0.33);
    float B = 0.45 * sigma2 / (sigma2 + 0.09);

    /* The term of one light, from its direction. */
    float orennayar(vector Ln)
    {
        extern normal Nf;
        extern vector V;
        extern float A, B;
        float cos_r = V . Nf, cos_i = Ln . Nf;
        float theta_r = acos(cos_r), theta_i = acos(cos_i);
        float alpha = max(theta_i, theta_r), beta = min(theta_i, theta_r);
        float cos_phi = normalize(V - Nf * cos_r) . normalize(Ln - Nf * cos_i);
        return cos_i * (A + B * max(0, cos_phi) * sin(alpha) * tan(beta));
    }

    color C = 0;
    illuminance(P, Nf, PI / 2) {
        C += Cl * orennayar(normalize(L));
    }
    return basecolor * (Ka * ambient() + Kd * C);
}

/* Rough metal: the highlight tinted by the base colour, little diffuse. */
color MaterialRoughMetal(normal Nf; color basecolor; float Ka, Kd, Ks, roughness)
{
    extern vector I;
    return basecolor * (Ka * ambient() + Kd * diffuse(Nf)
                        + Ks * specular(Nf, -normalize(I), roughness));
}

/* A reflection lookup, with the Fresnel weights handed back to the caller. */
color ReflectionFresnel(normal Nf; vector In; float eta; string envname;
                        output float Kr, Kt)
{
    vector R, T;
    fresnel(In, Nf, eta, Kr, Kt, R, T);
    color C = 0;
    if (envname != "")
        C = color environment(envname, R, "blur", 0.01);
    return C;
}

#endif /* MATERIAL_H */
