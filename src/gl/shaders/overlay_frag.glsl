in vec3 vColor;
out vec4 fragColor;

void main() { fragColor = ILLUM_OUTPUT(vec4(vColor, 1.0)); }
