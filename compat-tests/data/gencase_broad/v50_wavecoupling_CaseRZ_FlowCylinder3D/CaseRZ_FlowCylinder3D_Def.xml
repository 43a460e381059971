<?xml version="1.0" encoding="UTF-8" ?>
<!-- Case name: CaseRz_uniformPBC_cylinder -->
<case>
	<casedef>
		<constantsdef>			
			<gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
			<rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
			<hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)"  />
			<gamma value="7" comment="Polytropic constant for water used in the state equation" />
			<speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
			<coefsound value="16" comment="Coefficient to multiply speedsystem" />
			<speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
			<coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
			<cflnumber value="0.2" comment="Coefficient to multiply dt" />
			<h value="0" auto="true" units_comment="metres (m)" />
			<b value="0" auto="true" units_comment="metres (m)" />
			<massbound value="0" auto="true" units_comment="kg" />
			<massfluid value="0" auto="true" units_comment="kg" />
		</constantsdef>
		<mkconfig boundcount="240" fluidcount="9">
		</mkconfig>
		<geometry>
			<definition dp="0.04" comment="Initial inter-particle distance" units_comment="metres (m)">
				<pointmin x="-0.5" y="-1" z="-0.02" />
				<pointmax x="3" y="1" z="0.98" />
			</definition>
			<commands>
				<mainlist>
					<setshapemode>dp | bound</setshapemode>
					<!--CREATION OF BOUNDARY PARTICLES (CYLINDER) -->
					<setmkbound mk="0"/>
					<setdrawmode mode="face" />
					<drawcylinder radius="0.15" objname="Cylinder">
						<point x="1" y="0" z="0" />
						<point x="1" y="0" z="0.6" />
					</drawcylinder>
					<!--CREATION OF BOUNDARY PARTICLES (TANK) -->
					<setmkbound mk="1"/>
					<drawbox objname="Box">
						<boxfill>bottom | front | back</boxfill>	
						<point x="-0.6" y="-0.5" z="0" />
						<size x="4.0" y="1.0" z="0.7" />
					</drawbox>
					<!--CREATION OF FLUID PARTICLES (FILLBOX WITH WATER) -->
					<setmkfluid mk="0"/>
					<fillbox x="0.5" y="0" z="0.2" objname="Water">
						<modefill>void</modefill>
						<point x="-0.6" y="-0.55" z="0" />
						<size x="4" y="1.1" z="0.3" />
					</fillbox>
					<shapeout file="" />
				</mainlist>
			</commands>
		</geometry>
	</casedef>
	<execution>
		<special>
		<!--APPLICATION OF RELAXATION ZONE TO CREATE A UNIFORM VELOCITY FIELD IN X- DIRECTION -->
			<relaxationzones>
				<rzwaves_uniform>
                    <start value="0.1" comment="Start time (default=0)" />
                    <duration value="0" comment="Duration, Zero is the end of simulation (default=0)" />
                    <domainbox>
                        <point x="0.0" y="-0.55" z="0" />
                        <size x="0.2" y="1.1" z="0.3" />
                        <direction x="1" y="0" z="0" />
                        <_rotateaxis angle="-45" anglesunits="degrees">
                            <point1 x="0.3" y="0" z="0" />
                            <point2 x="0.3" y="1" z="0" />
                        </_rotateaxis>
                    </domainbox>                    
                    <velocitytimes comment="Uniform velocity in time">
                        <timevalue time="0.0" v="0" />
                        <timevalue time="1.5" v="0.3" />
                        <timevalue time="3.0" v="0.4" />
                        <timevalue time="10.0" v="0.4" />
                    </velocitytimes>
                    <coefdt value="1000" comment="Multiplies by dt value in the calculation (using 0 is not applied) (default=1000)" />
                    <function psi="0.1" beta="4" comment="Coefficients in funtion for velocity (def. psi=0.9, beta=1)" />
                </rzwaves_uniform>
			</relaxationzones>
		</special>
		<parameters>
			<parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
			<parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
			<parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
			<parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
			<parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
			<parameter key="Visco" value="0.01" comment="Viscosity value" /> % Note alpha can depend on the resolution. A value of 0.01 is recommended for near irrotational flows.
			<parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
			<parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
			<parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
			<parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
			<parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
			<parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
			<parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
			<parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
			<parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
			<parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
			<parameter key="TimeMax" value="12" comment="Time of simulation" units_comment="seconds" />
			<parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
			<parameter key="PartsOutMax" value="1.0" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
			<parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
			<parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
			<parameter key="XPeriodicIncY" value="0.0"/>
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
		</parameters>
	</execution>
</case>
