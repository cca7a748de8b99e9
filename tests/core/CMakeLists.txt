bk_add_test(test_similarity test_similarity.c)
bk_add_test(test_boundary test_boundary.c)
bk_add_test(test_api test_api.c bkapi)
bk_add_test(test_accuracy test_accuracy.c)
