<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.033 (14-11-2016)" date="04-05-2017 16:10:43">
    <casedef>
        <constantsdef>            
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0.8" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.3" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.05" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-2" y="-1" z="-1" />
                <pointmax x="21" y="1" z="8" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
					<!-- Domain -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>right</boxfill>
                        <point x="17" y="-2" z="0" />
                        <size x="3" y="4" z="4" />
                    </drawbox>
					<!-- Rope -->
					<setmkbound mk="1" />
					<drawline>
                        <point x="0" y="0" z="5" />
                        <point x="20" y="0" z="2" />
                    </drawline>
					<!-- Body -->
                    <setmkbound mk="2" />
                    <rotateline ang="81.47">
                        <point x="0" y="0" z="5" />
                        <point x="0" y="1" z="5" />
                    </rotateline>
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="4.8" />
                        <size x="2" y="0.3" z="0.4" />
                    </drawbox>
					<shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="2" rhopbody="1.0" property="soft-wood"/>
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="steel" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
				<savedata value="-1" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
				<schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision>
				    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
				</collision>
                <bodyfixed id="domain" mkbound="0" modelfile="AutoActual" modelnormal="invert" />
                <bodyfloating id="body" mkbound="2" modelfile="AutoActual" />
				<!-- Rope -->
				<link_pointline idbody1="body">
					<slidingvector x="20" y="0" z="-3" comment="Sliding vector direction" />
					<rotpoint x="0" y="0" z="5" comment="Sliding point in the body" />
					<rotvector x="0" y="1" z="0" comment="Vector direction for rotation, use (0,0,0) for spheric joint (default=(0,0,0))" />
					<stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
					<damping value="0" comment="Torsional damping [Nms/rad]" />
				</link_pointline>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="6" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="-1" y="-2.5" z="-1" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="23" y="2.5" z="8" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
