This is a note, not a keyword deck.
No line of it starts with a star.
