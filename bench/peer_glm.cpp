// peer_glm.cpp -- a loop over glm::catmullRom on glm::vec1: what a C++ user would reach for instead.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/ext/vector_float1.hpp>
#include <glm/gtx/spline.hpp>
#include "peers.hpp"

TMK_PEER_SIG(tmk_peer_glm)
{
    (void)mf;
    for (size_t i = 0; i < n; i++)
        out[i] = glm::catmullRom(glm::vec1(k0[i]), glm::vec1(k1[i]), glm::vec1(k2[i]),
                                 glm::vec1(k3[i]), t[i]).x;
}
