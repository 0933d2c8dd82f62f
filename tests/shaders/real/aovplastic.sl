/*
 * aovplastic: plastic that also writes its lighting components to output parameters for
 * compositing (ambient, diffuse, specular), honours lights' __nonspecular through
 * lightsource(), asks the renderer about itself and prints once what it is running with.
 * Strings are compared with ==, built with format() and concat(), matched with match().
 */
//! test run
//! vars: Ci,aov_diffuse,aov_specular
//! light: key
surface aovplastic(
    float Ka = 1, Kd = 0.5, Ks = 0.5, roughness = 0.1;
    color specularcolor = 1;
    string texturename = "";
    output varying color aov_ambient = 0, aov_diffuse = 0, aov_specular = 0)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color base = Cs;
    if (texturename != "") {
        float channels = 0;
        if (textureinfo(texturename, "channels", channels) == 1 && channels >= 3)
            base *= color texture(texturename, s, t);
    }
    string renderer = "";
    rendererinfo("renderer", renderer);
    uniform float resolution[2] = {0, 0};
    option("Format", resolution);
    string label = concat("aovplastic/", format("%g", roughness));
    if (match("^aov", label) == 1 && renderer == "never")
        printf("%s on %s at %g x %g\n", label, renderer, resolution[0], resolution[1]);

    aov_ambient = Ka * ambient();
    aov_diffuse = Kd * diffuse(Nf);
    color spec = 0;
    illuminance(P, Nf, PI / 2) {
        float nonspec = 0;
        lightsource("__nonspecular", nonspec);
        if (nonspec == 0) {
            vector H = normalize(normalize(L) + V);
            spec += Cl * pow(max(0, Nf . H), 1 / roughness);
        }
    }
    aov_specular = Ks * specularcolor * spec;
    Oi = Os;
    Ci = Os * (base * (aov_ambient + aov_diffuse) + aov_specular);
}

light key(float intensity = 1; point from = point(0, 0, -1); float __nonspecular = 0)
{
    illuminate(from)
        Cl = intensity;
}
