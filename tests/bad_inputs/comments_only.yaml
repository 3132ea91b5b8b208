# a task that was never written

   
