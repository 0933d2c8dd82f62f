// PRMan 13's bake3d() and texture3d(), PRMan 12's bake() and the image-based
// indirectdiffuse(envmap, N), as Aqsis's envlight.sl and 3Delight's GI lights call them:
// no point cloud or bake file is written or read here, so bake3d answers 0 (nothing
// written), texture3d 0 (nothing found) and leaves its "name", output pairs alone, and with
// no prefiltered environment indirectdiffuse is black. Ci = (0.25, 0.5, 0.75) + 0 + 0 + 0;
// Oi = (1, 0.5, 0) from the untouched radiosity and the two answers.
//! test run
//! grid: 3x2
//! vars: Ci,Oi
//! at: 2,1 Ci = 0.25, 0.5, 0.75
//! at: 2,1 Oi = 1, 0.5, 0
surface point_clouds(string cloud = "scene.ptc", envmap = "sky.tex") {
    normal Nn = normalize(N);
    color radiosity = color(0.25, 0.5, 0.75);
    float area = 0.5;
    float baked = bake3d(cloud, "_radiosity,_area", P, Nn, "interpolate", 1,
                         "_radiosity", radiosity, "_area", area);
    float found = texture3d(cloud, P, Nn, "_radiosity", radiosity, "_area", area);
    bake(concat(cloud, ".bake"), s, t, radiosity);
    Ci = radiosity + baked + found + indirectdiffuse(envmap, Nn, "samples", 16);
    Oi = color(1 + baked, area, found);
}
