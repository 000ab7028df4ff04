include(GoogleTest)
# One executable per folder of tests, each *_test.cpp in it picked up by foglab_add_test.
foglab_add_test(core DEPS foglab::core)
foglab_add_test(config DEPS foglab::config)
foglab_add_test(plant DEPS foglab::plant)
foglab_add_test(loop DEPS foglab::loop)
foglab_add_test(stimulus DEPS foglab::stimulus)
foglab_add_test(io DEPS foglab::io)
foglab_add_test(cli DEPS foglab::core nlohmann_json::nlohmann_json)
