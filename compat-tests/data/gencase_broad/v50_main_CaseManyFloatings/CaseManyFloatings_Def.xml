<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 MkWord v4.0.054 (08-11-2017)" date="10-11-2017 12:42:06">
    <casedef>
        <constantsdef>            
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="2" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="65520" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-20" y="0" z="-0.5" />
                <pointmax x="28" y="0" z="140" />
            </definition>
            <commands>
                <list name="Sphere" printcall="false">
                    <drawsphere radius="0.04">
                        <point x="0" y="0" z="0" />
                    </drawsphere>
                    <setmknextbound next="true" />
                    <move x=".15" y="0" z="0" />
                </list>
                <list name="Sphere10" printcall="false">
                    <runlist name="Sphere" times="10"/>
                </list>
                <list name="SphereRow50" printcall="false">
                    <matrixsave />
                    <runlist name="Sphere10" times="5"/>
                    <matrixload />
                </list>
                <list name="SphereRow100" printcall="false">
                    <runlist name="SphereRow50" />
                    <move x="0.1" y="0" z="0.15" />
                    <runlist name="SphereRow50" />
                    <move x="-0.1" y="0" z="0.15" />
                </list>
                <list name="SphereRow1000" printcall="false">
                    <runlist name="SphereRow100" times="10"/>
                </list>
                <list name="SphereRow10000" printcall="false">
                    <runlist name="SphereRow1000" times="10"/>
                </list>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setdpctes ctespherenumsides="12" />
                    <!-- Box -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-8" y="-1" z="-0.1" />
                        <size x="24" y="1" z="0.1" />
                    </drawbox>
                    <!-- 2000 Floatings -->
                    <setmkbound mk="1" />
                    <move x="0.2" y="0" z="0.2" />
                    <runlist name="SphereRow1000" times="2"/>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1-1000" relativeweight="0.3" property="hard-wood" />
            <floating mkbound="1001-2000" relativeweight="0.3" property="pvc" />
            <floating mkbound="2001-42000" relativeweight="0.3" property="pvc" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="steel" />
            </links>
        </properties>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (def=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Eulerian equations (def=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (def=1)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity Formulation 1:Artificial, 2:Laminar+SPS (def=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
			<parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="2" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0" comment="Time to freeze the floatings at simulation start (warmup) (def=0)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="2.0" comment="Time of simulation" />
            <parameter key="TimeOut" value="0.01" comment="Time between output files" />
            <parameter key="PartsOutMax" value="1" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
