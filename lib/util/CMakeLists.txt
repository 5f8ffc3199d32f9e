# lib/util: small building blocks of the engines that belong to no layer of the formalism (parked
# threads; the header-only FlatKeyMap and HugePages). Depends on nothing of mrsc.
add_library(mrsc_util STATIC WorkerPool.cpp)
target_link_libraries(mrsc_util PUBLIC mrsc_headers PRIVATE Threads::Threads)
