/* Symbol visibility for libareal. The library is built with hidden visibility; only what
 * carries AREAL_API is exported. Static builds define AREAL_STATIC. */
#ifndef AREAL_EXPORT_H
#define AREAL_EXPORT_H

#if defined(AREAL_STATIC)
#define AREAL_API
#elif defined(_WIN32)
#if defined(AREAL_BUILDING)
#define AREAL_API __declspec(dllexport)
#else
#define AREAL_API __declspec(dllimport)
#endif
#else
#define AREAL_API __attribute__((visibility("default")))
#endif

#endif /* AREAL_EXPORT_H */
