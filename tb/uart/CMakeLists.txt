# SPDX-License-Identifier: Apache-2.0
# polardot-uart: the frames against docs/formats.md, and the real tool
# against a fake board (fake_board.cpp, a thread on a pseudo-terminal) with
# each of its faults.
polardot_catch_test(test_uart_frames uart SOURCES test_frames.cpp LINKS polardot_uart)
polardot_catch_test(test_uart_tool uart SOURCES test_uart_tool.cpp fake_board.cpp
                    LINKS polardot_uart Threads::Threads TIMEOUT 60)
