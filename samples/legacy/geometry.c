/* The samples' own sphere, written as period code: immediate mode, one quad strip per stack. */
#include <math.h>

#include "sample.h"

void sample_sphere(double radius, int slices, int stacks) {
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < stacks; ++i) {
    const double lat0 = pi * (-0.5 + (double)i / stacks), lat1 = pi * (-0.5 + (double)(i + 1) / stacks);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double lng = 2 * pi * (double)j / slices;
      const double x = cos(lng), y = sin(lng);
      glNormal3d(x * cos(lat1), y * cos(lat1), sin(lat1));
      glVertex3d(radius * x * cos(lat1), radius * y * cos(lat1), radius * sin(lat1));
      glNormal3d(x * cos(lat0), y * cos(lat0), sin(lat0));
      glVertex3d(radius * x * cos(lat0), radius * y * cos(lat0), radius * sin(lat0));
    }
    glEnd();
  }
}
