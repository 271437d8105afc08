// Phong lighting with point lights; every light is evaluated every frame.
// Attenuation falls smoothly to zero at the light's range so a light far away costs a
// pixel nothing visible and never divides by zero.

vec3 phongDirect(vec3 P, vec3 N, vec3 V, vec3 diffuse, vec3 specular, float shininess) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < lightCount.x && i < MAX_LIGHTS; ++i) {
        vec3 toLight = lightPositionRange[i].xyz - P;
        float d = length(toLight);
        if (d <= 1e-6) continue;
        vec3 L = toLight / d;
        float range = max(lightPositionRange[i].w, 1e-6);
        float falloff = clamp(1.0 - d / range, 0.0, 1.0);
        falloff *= falloff;
        float nl = max(dot(N, L), 0.0);
        vec3 R = reflect(-L, N);
        // max(shininess, 1): pow(0, 0) is undefined in GLSL.
        float spec = nl > 0.0 ? pow(max(dot(R, V), 0.0), max(shininess, 1.0)) : 0.0;
        sum += lightColor[i].rgb * falloff * (diffuse * nl + specular * spec);
    }
    return sum;
}
