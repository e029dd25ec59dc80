// Terrain shadow pass fragment stage: depth only (the rasterizer's), no colour.
void main() {}
