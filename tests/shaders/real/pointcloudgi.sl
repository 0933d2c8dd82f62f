/*
 * pointcloudgi: a global-illumination light in the manner of the point-cloud GI lights of
 * the PRMan 13 era (Aqsis's and 3Delight's examples): it shines from just above each lit
 * point along the surface's shading normal Ns, first looks for cached radiosity with
 * texture3d(), falls back to occlusion() under an image-based sky from indirectdiffuse(),
 * tilts the sky by how squarely the viewer (the surface's I) faces the point, and bakes the
 * result with bake3d() when asked. Nothing is cached here, so the fallback runs. It lights a
 * bumped card, whose tilted N is the Ns the light sees.
 */
//! test run
//! light: pointcloudgi bake=1
surface pointcloudgi_card(float Kd = 0.8, bumpfreq = 6)
{
    N = normalize(N + 0.2 * vector(sin(bumpfreq * s), cos(bumpfreq * t), 0));
    color gi = 0;
    illuminance (P)
        gi += Cl;
    Oi = Os;
    Ci = Os * Cs * Kd * gi;
}

light pointcloudgi(
    float intensity = 1, samples = 16, bake = 0, facing = 0.3;
    color skycolor = color(0.6, 0.7, 0.9);
    string cache = "gi.ptc", envmap = "")
{
    normal Nn = normalize(Ns);
    illuminate (Ps + Nn) {
        color radiosity = 0;
        float cached = texture3d(cache, Ps, Nn, "_radiosity", radiosity);
        if (cached == 0) {
            float occluded = occlusion(Ps, Nn, samples, "maxdist", 5);
            color sky = skycolor;
            if (envmap != "")
                sky = indirectdiffuse(envmap, Nn, "samples", samples);
            radiosity = (1 - occluded) * sky;
        }
        float view = abs(normalize(I) . Nn);
        Cl = intensity * radiosity * mix(1, view, facing);
        if (bake != 0)
            bake3d(cache, "_radiosity", Ps, Nn, "_radiosity", Cl);
    }
}
