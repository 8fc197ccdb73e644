// symbolic/ writes generated/, never includes it.
#include "symbolic/law.hpp"
#include <ginac/ginac.h>
#include "generated/catalogue.hpp"
