/* Text into XML (JUnit reports, the XTCE export, the campaign's HTML report): the five characters
 * with a meaning in markup escaped, and the control characters XML 1.0 forbids left out. */
#ifndef ARTSS_XMLESC_H
#define ARTSS_XMLESC_H

#include <stdio.h>

void xml_escape(FILE *f, const char *s);

#endif
