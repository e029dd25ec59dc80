// Writes one uniform colour everywhere: the GL layer's tests, and the cost floor of a bare full-screen pass.
uniform vec4 color;

out vec4 frag_color;

void main() { frag_color = color; }
