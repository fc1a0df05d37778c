# The language front end: never sees Bullet or SUNDIALS.
sp_add_library(stylephase_spec DIRS spec DEPS fmt::fmt OpenSSL::Crypto)
sp_add_library(stylephase_dsl DIRS . EXCLUDE "/dsl/spec/" DEPS stylephase_spec fmt::fmt urdfdom::urdfdom_model Eigen3::Eigen)
