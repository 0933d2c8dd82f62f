/*
 * windowlight: light through a window: a distant light whose beam is cut into panes by
 * mullions, with an optional gobo texture per pane looked up by the four-corner form of
 * texture(), choosing the map from a string array by a uniform index.
 */
//! test run
//! light: windowlight
surface windowlight_card(float Kd = 1)
{
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * Cs * Kd * diffuse(Nf);
}

light windowlight(
    float intensity = 1; color lightcolor = color(1, 0.95, 0.85);
    point from = point "shader" (0, 0, -1), to = point "shader" (0, 0, 0);
    float panes = 3, mullion = 0.04, gobo = 0)
{
    string gobos[3] = { "", "pane_frost.tx", "pane_lead.tx" };
    uniform float which = clamp(gobo, 0, 2);
    solar(to - from, 0) {
        point Pl = transform("shader", Ps);
        float x = xcomp(Pl) * 0.5 + 0.5, y = ycomp(Pl) * 0.5 + 0.5;
        float px = mod(x * panes, 1), py = mod(y * panes, 1);
        float open = smoothstep(0, mullion, px) * (1 - smoothstep(1 - mullion, 1, px)) *
                     smoothstep(0, mullion, py) * (1 - smoothstep(1 - mullion, 1, py));
        color tint = 1;
        if (gobos[which] != "") {
            float d = 0.5 / panes;
            tint = color texture(gobos[which], x - d, y - d, x + d, y - d, x - d, y + d, x + d, y + d);
        }
        Cl = intensity * lightcolor * tint * open;
    }
}
