// The terrain's coverage for the silhouette filter's multisampled variant (antialias.frag.glsl, COVERAGE):
// 1 in every sample a terrain triangle covers, drawn without a depth test into a multisampled target whose
// resolve is the covered fraction of each pixel.
out vec4 frag_color;

void main() { frag_color = vec4(1.0); }
