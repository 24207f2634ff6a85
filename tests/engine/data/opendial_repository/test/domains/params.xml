<?xml version="1.0" encoding="UTF-8"?>

<parameters>

	<variable id="theta_1">
		<distrib type="gaussian">
			<mean>0.5</mean>
			<variance>3</variance>
		</distrib>
	</variable>

	<variable id="theta_2">
		<distrib type="gaussian">
			<mean>2</mean>
			<variance>0.5</variance>
		</distrib>
	</variable>

	<variable id="theta_3">
		<distrib type="uniform">
			<min>0.7</min>
			<max>0.9</max>
		</distrib>
	</variable>

	<variable id="theta_4">
		<distrib type="dirichlet">
			<alpha>40</alpha>
			<alpha>80</alpha>
		</distrib>
	</variable>


	<variable id="theta_5">
		<distrib type="dirichlet">
			<alpha>1</alpha>
			<alpha>3</alpha>
			<alpha>3</alpha>
		</distrib>
	</variable>

	<variable id="theta_6">
		<distrib type="gaussian">
			<mean>1</mean>
			<variance>0.1</variance>
		</distrib>
	</variable>

	<variable id="theta_7">
		<distrib type="gaussian">
			<mean>2</mean>
			<variance>0.2</variance>
		</distrib>
	</variable>



	<variable id="theta_8">
		<distrib type="uniform">
			<min>0.5</min>
			<max>1.5</max>
		</distrib>
	</variable>
</parameters>