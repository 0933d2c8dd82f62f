/* exp, log and pow at shading rates: exponential fog over depth, a gamma curve and a
   log-based contrast, as fog, depthcue and gamma/bias/gain shaders use them. */
surface expfog(float density = 0.35, gamma = 2.2) {
    float depth = 1 + 40 * t;
    float fog = exp(-density * depth);
    float shade = pow(s, 1 / gamma);
    float contrast = log(1 + 9 * u) / log(10);
    Ci = mix(color(0.6, 0.7, 0.8), Cs * shade, fog) * contrast;
    Oi = Os;
}
