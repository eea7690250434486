from tread.cli import main


def test_no_command_is_a_usage_error():
    assert main([]) == 2
