/*
 * slideprojector: a light that projects a slide: the surface point is taken into the
 * light's own space (a perspective frame built from its position and aim), mapped to slide
 * coordinates by the field of view, and looked up with texture() and its blur and fill
 * options; a missing slide shows the fill colour. The slide's file name comes from a base
 * name and the frame number, built with format() and concat(). Outside the slide: no light.
 */
//! test run
//! light: slideprojector
light slideprojector(float intensity = 1, fieldofview = 0.8;
                     point from = point(0, 0, -1), to = point(0, 0, 1);
                     vector up = vector(0, 1, 0);
                     string slidename = "", slidebase = "slide"; float frame = 12;
                     float blur = 0.02)
{
    /* A slide per frame unless one is named: slide.0012.tx. */
    string name = slidename;
    if (name == "")
        name = concat(format("%s.%04d", slidebase, frame), ".tx");
    vector zdir = normalize(to - from);
    vector xdir = normalize(up ^ zdir);
    vector ydir = zdir ^ xdir;
    float spread = 1 / tan(fieldofview / 2);
    illuminate(from, zdir, atan(sqrt(2) / spread)) {
        float z = L . zdir;
        float ss = 0.5 + 0.5 * spread * (L . xdir) / z;
        float tt = 0.5 - 0.5 * spread * (L . ydir) / z;
        color slide = 0;
        if (ss >= 0 && ss <= 1 && tt >= 0 && tt <= 1)
            slide = color texture(name, ss, tt, "blur", blur, "fill", 0.5);
        Cl = intensity * slide;
    }
}

surface card(float Kd = 1)
{
    Ci = Cs * Kd * diffuse(faceforward(normalize(N), I));
}
