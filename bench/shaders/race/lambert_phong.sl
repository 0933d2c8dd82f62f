/* Race workload 5: Lambert + Phong (exponent 10) summed over the group's lights
   (run with three point lights). */
surface lambert_phong(float Kd = 0.7, Ks = 0.3, exponent = 10;
                      color specularcolor = 1)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color diff = 0, spec = 0;
    illuminance (P, Nf, PI / 2) {
        vector Ln = normalize(L);
        diff += Cl * (Ln . Nf);
        vector H = normalize(Ln + V);
        spec += Cl * pow(max(Nf . H, 0), exponent);
    }
    Ci = Cs * Kd * diff + specularcolor * Ks * spec;
    Oi = 1;
}
