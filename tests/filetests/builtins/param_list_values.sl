// The parameter lists of the ray-traced lookups take strings and colors too (point-based
// occlusion's "filename", indirectdiffuse's "environmentmap" and "environmentcolor").
//! test check
surface param_list_values(string cloud = ""; string envmap = "") {
    color env = 0;
    color ind = indirectdiffuse(P, N, 0, "filename", cloud, "maxsolidangle", 0.03);
    ind += indirectdiffuse(P, N, 16, "environmentmap", envmap, "environmentcolor", env);
    float occ = occlusion(P, N, 16, "hitsides", "both", "maxdist", 10);
    Ci = ind + env + occ;
}
