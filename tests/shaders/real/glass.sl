/*
 * glass: Fresnel-weighted reflection and refraction. The reflected colour comes from an
 * environment map when one is named, else from trace(); the refracted ray is traced too,
 * tinted by the glass colour. A phong highlight sits on top.
 */
//! test run
//! light: window
surface glass(
    float Ka = 0, Ks = 0.6, Kr = 1, Kt = 1, eta = 1.5, size = 60;
    color glasscolor = color(0.9, 0.97, 0.95);
    string envname = "", envspace = "world")
{
    normal Nf = faceforward(normalize(N), I);
    vector In = normalize(I);
    float kr, kt;
    vector R, T;
    fresnel(In, Nf, (In . Nf < 0) ? 1 / eta : eta, kr, kt, R, T);
    color reflected, refracted;
    if (envname != "") {
        vector Rw = vtransform(envspace, R);
        reflected = color environment(envname, Rw);
    } else {
        reflected = trace(P, R);
    }
    refracted = color trace(P, T);
    Oi = 1;
    Ci = Ka * ambient() + Kr * kr * reflected + Kt * kt * glasscolor * refracted +
         Ks * phong(Nf, -In, size);
}

light window(float intensity = 1; point from = point(1, 1, -1))
{
    illuminate(from)
        Cl = intensity;
}
