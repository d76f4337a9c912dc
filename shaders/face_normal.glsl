// The triangle's geometric normal in a fragment shader, without gl_PrimitiveID
// or a buffer read: a fragment shader that reads gl_PrimitiveID makes lavapipe
// run its primitive assembler for every draw (~50 ns per triangle,
// docs/peers.md), and the face-normal buffer read is a per-lane loop.
//
// The screen-space derivatives of the interpolated world position lie in the
// triangle's plane (lavapipe's helper lanes extrapolate the same plane), and
// with Vulkan's framebuffer axes (x right, y down) their cross product points
// away from the viewer whichever way the triangle winds: on a front face the
// counter-clockwise side (the face normal's) is the other way. Unnormalised.
// Call it in uniform control flow (derivatives are undefined elsewhere).
#ifndef VKPHONG_FACE_NORMAL_GLSL
#define VKPHONG_FACE_NORMAL_GLSL
vec3 face_normal_from_derivatives(vec3 P) {
  vec3 n = cross(dFdx(P), dFdy(P));
  return gl_FrontFacing ? -n : n;
}
#endif
