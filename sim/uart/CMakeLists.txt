# SPDX-License-Identifier: Apache-2.0
# polardot-uart: angle vectors to a polardot board over a serial port
# (docs/formats.md, "The UART frames (the boards)"), every result checked
# against the golden model.  The library: the frames of both sides (the
# board's for the tests' fake board), the termios port, the window and
# resend loop, the summary.  No Verilated model: the fuzz build builds it.
polardot_sim_library(polardot_uart SOURCES frames.cpp serial_port.cpp client.cpp uart_summary.cpp
                     LINKS polardot_cli polardot_harness polardot_check polardot_vectors
                           polardot_golden)
polardot_sim_tool(polardot-uart polardot_uart.cpp polardot_uart)
