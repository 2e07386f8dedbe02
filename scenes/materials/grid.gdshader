// A world-space grid on a flat colour: floors and blocks read scale and motion without textures.
shader_type spatial;

uniform vec4 base_color : source_color = vec4(0.45, 0.47, 0.5, 1.0);
uniform vec4 line_color : source_color = vec4(0.3, 0.31, 0.34, 1.0);
// Metres between major lines; minor lines are a quarter of it.
uniform float cell_size = 1.0;
uniform float line_width = 0.03;

varying vec3 world_position;
varying vec3 world_normal;

void vertex() {
	world_position = (MODEL_MATRIX * vec4(VERTEX, 1.0)).xyz;
	world_normal = normalize((MODEL_MATRIX * vec4(NORMAL, 0.0)).xyz);
}

float grid(vec2 p, float size, float width) {
	vec2 cell = abs(fract(p / size - 0.5) - 0.5) * size;
	return 1.0 - step(width, min(cell.x, cell.y));
}

void fragment() {
	vec3 n = abs(world_normal);
	vec2 p = n.y > 0.5 ? world_position.xz : (n.x > 0.5 ? world_position.zy : world_position.xy);
	float major = grid(p, cell_size, line_width);
	float minor = grid(p, cell_size * 0.25, line_width * 0.4) * 0.25;
	ALBEDO = mix(base_color.rgb, line_color.rgb, max(major, minor));
	ROUGHNESS = 0.9;
}
