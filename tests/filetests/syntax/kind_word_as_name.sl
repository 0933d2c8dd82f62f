// The shader-kind words name parameters and variables, as in `color light = color (1,.3,.2);`
// of a RenderMan Repository skin shader (IDscartissue) that the SL compilers of its day took:
// a kind word is a shader's kind only first at file scope, message passing before a '('.
//! test check
surface kind_word_as_name(color light = 1; float volume = 0.5) {
    color dark = 0.1, surface = mix(dark, light, volume);
    float displacement;
    displacement = volume * 2;
    surface += displacement;
    Ci = surface;
}
