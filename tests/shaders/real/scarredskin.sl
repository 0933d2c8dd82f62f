/*
 * scarredskin: a fleshy surface in the manner of the RenderMan Repository's skin shaders,
 * whose locals are named with shader-kind words as those shaders' compilers allowed
 * (`color light = …`, `float volume`): a light and a dark tone mixed by turbulent noise,
 * raised welts from a cell pattern, and a waxy plastic sheen.
 */
//! test run
//! light: skinkey
surface scarredskin(float Ka = 0.3, Kd = 0.7, Ks = 0.2, roughness = 0.3, freq = 5)
{
    color light = color(1, 0.75, 0.65), dark = color(0.55, 0.2, 0.2);
    point PP = transform("shader", P) * freq;
    float volume = 0, scale = 1, octave;
    for (octave = 0; octave < 4; octave += 1) {
        volume += abs(2 * noise(PP * scale) - 1) / scale;
        scale *= 2;
    }
    float welt = smoothstep(0.35, 0.5, float cellnoise(PP * 0.5));
    color surface = mix(dark, light, clamp(volume, 0, 1));
    surface = mix(surface, dark * 0.8, welt * 0.5);
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * (surface * (Ka * ambient() + Kd * diffuse(Nf)) +
               Ks * specular(Nf, -normalize(I), roughness));
}

light skinkey(float intensity = 2; point from = point(0.5, 0.5, -1))
{
    illuminate (from)
        Cl = intensity / (1 + L . L);
}
