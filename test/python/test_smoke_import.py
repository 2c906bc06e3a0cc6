import dynamic_gap


def test_core_module_is_compiled_extension():
    assert dynamic_gap._core.__file__.endswith(".so")
