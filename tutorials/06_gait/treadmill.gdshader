// The treadmill's belt: slats across it, moved backwards by `scroll` (metres) so the belt runs
// under a walker that stays in place.
shader_type spatial;

uniform vec4 belt_color : source_color = vec4(0.2, 0.21, 0.24, 1.0);
uniform vec4 slat_color : source_color = vec4(0.34, 0.36, 0.4, 1.0);
// Metres between two slats.
uniform float slat_spacing = 0.25;
// How far the belt has run, in metres (+Z: backwards for a walker facing −Z).
uniform float scroll = 0.0;

varying vec3 local_position;

void vertex() {
	local_position = VERTEX;
}

void fragment() {
	float d = fract((local_position.z - scroll) / slat_spacing);
	float slat = 1.0 - step(0.12, d);
	ALBEDO = mix(belt_color.rgb, slat_color.rgb, slat);
	ROUGHNESS = 0.85;
}
