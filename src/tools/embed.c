/* embed: writes a text file as a C string constant, so the default scene lives in the binary
 * and the program works from any folder. Usage: embed INPUT OUTPUT SYMBOL */
#include <stdio.h>

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: embed INPUT OUTPUT SYMBOL\n");
        return 2;
    }
    FILE *in = fopen(argv[1], "rb");
    FILE *out = fopen(argv[2], "wb");
    if (!in || !out) {
        perror("embed");
        return 1;
    }
    fprintf(out, "/* Generated from %s by embed; do not edit. */\nconst char %s[] = {\n", argv[1],
            argv[3]);
    int c, n = 0;
    while ((c = fgetc(in)) != EOF)
        fprintf(out, "%d,%s", c, ++n % 20 ? "" : "\n");
    fprintf(out, "0};\n");
    int failed = ferror(in) || fclose(out) != 0;
    fclose(in);
    return failed;
}
